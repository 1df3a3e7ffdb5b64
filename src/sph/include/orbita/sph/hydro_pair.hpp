#pragma once
// Per-pair SPH terms, separate from the loops that apply them.
// Notation: dx = r_i - r_j, v_ij = v_i - v_j, F = (1/r) dW/dr so that grad_i W_ij = F dx.
#include <algorithm>
#include <cmath>

namespace orbita::sph {

// Monaghan (1997) signal-velocity viscosity, Pi_ij = -(alpha_ij/2) v_sig w_ij / rho_ij with
// w_ij = v_ij . r_hat, v_sig = c_i + c_j - beta w_ij, applied only to approaching pairs
// (Price 2012, J. Comp. Phys. 231, 759, eqs. 101-103 with alpha = 1, beta = 2 by default).
inline double viscous_pi(double w, double ci, double cj, double alpha_ij, double beta,
                         double rho_mean) {
  if (w >= 0.0) return 0.0;
  const double vsig = ci + cj - beta * w;
  return -0.5 * alpha_ij * vsig * w / rho_mean;
}

// Signal speed of the pair for the Courant condition (Price et al. 2018, PASA 35, e031, eq. 73),
// as Phantom's force routine computes it: max(c_i - beta w, c_j - beta w) =
// max(c_i, c_j) - beta w_ij, the larger sound speed plus beta times the approach speed (a
// receding pair lowers it; the Courant step floors it at c_i and scales it by max(alpha_i, 1),
// timestep.hpp). The viscosity's c_i + c_j - beta w (above) is the dissipation's speed, not the
// one information crosses a kernel with; with it the step would be ~2x shorter in subsonic gas
// for no gain in accuracy.
inline double signal_speed(double w, double ci, double cj, double beta) {
  return std::max(ci, cj) - beta * w;
}

// Price (2008, J. Comp. Phys. 227, 10040) artificial conductivity: signal speed
// sqrt(|P_i - P_j| / rho_ij); du_i/dt += m_j alpha_u v_sig^u (u_i - u_j) / rho_ij * Fbar_ij r_ij.
inline double conductivity_rate(double Pi, double Pj, double ui, double uj, double alpha_u,
                                double rho_mean, double dWdr_mean) {
  const double vsig_u = std::sqrt(std::abs(Pi - Pj) / rho_mean);
  return alpha_u * vsig_u * (ui - uj) / rho_mean * dWdr_mean;
}

}  // namespace orbita::sph
