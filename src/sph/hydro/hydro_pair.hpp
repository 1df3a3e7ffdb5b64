#pragma once
// Per-pair SPH terms, separate from the loops that apply them.
// Notation: dx = r_i - r_j, v_ij = v_i - v_j, F = (1/r) dW/dr so that grad_i W_ij = F dx.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "orbita/sph/gas_state.hpp"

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

// The state of particle i that its pair terms read, and the switches of the force loop.
struct PairParticle {
  double x, y, z, vx, vy, vz, h, rho, c, P, u, pterm, alpha;
};
struct PairSwitches {
  bool lecture, viscosity, conductivity;
  double beta, alpha_u;
};
// Running sums over the neighbours of i: acceleration, the v_ij . grad W sum (du/dt and div v),
// the dissipative du/dt and the largest pair signal speed.
struct PairSums {
  double ax = 0, ay = 0, az = 0, du = 0, dv = 0, vsig = 0;
};

// Adds neighbour j at separation (dx, dy, dz), |r_ij|^2 = r2, to the sums of i. pterm is
// P/(Omega rho^2) (symmetric form) or P/rho (the lecture's form) of every particle.
// Symmetric momentum and energy equations (Price 2012, eqs. 35 and 37):
//   dv_i/dt = -sum_j m_j [P_i/(Omega_i rho_i^2) grad_i W(h_i) + P_j/(Omega_j rho_j^2) grad_i
//   W(h_j)] du_i/dt = P_i/(Omega_i rho_i^2) sum_j m_j v_ij . grad_i W(h_i)
// plus artificial viscosity and conductivity with the mean kernel gradient. The lecture's form:
//   dv_i/dt = -(1/rho_i) sum_j m_j (P_j/rho_j) grad_i W(h_i).
template <class Kern>
inline void add_pair(PairSums& a, const PairParticle& i, const GasState& s, std::uint32_t j,
                     double dx, double dy, double dz, double r2, const double* pterm,
                     const PairSwitches& o) {
  const double r = std::sqrt(r2);
  const double Fi = Kern::grad_factor(r, i.h);
  const double Fj = Kern::grad_factor(r, s.h[j]);
  const double mj = s.m[j];
  const double vdx = (i.vx - s.vx[j]) * dx + (i.vy - s.vy[j]) * dy + (i.vz - s.vz[j]) * dz;
  double fpair = o.lecture ? pterm[j] / i.rho * Fi : i.pterm * Fi + pterm[j] * Fj;
  a.du += mj * vdx * Fi;
  const double Fbar = 0.5 * (Fi + Fj);
  const double w = vdx / r;
  a.vsig = std::max(a.vsig, signal_speed(w, i.c, s.cs[j], o.beta));
  if (o.viscosity) {
    const double rhobar = 0.5 * (i.rho + s.rho[j]);
    // Without per-particle values every alpha is i's: 0.5 (a + a) = a exactly.
    const double alpha_ij = s.alpha.empty() ? i.alpha : 0.5 * (i.alpha + s.alpha[j]);
    const double Pij = viscous_pi(w, i.c, s.cs[j], alpha_ij, o.beta, rhobar);
    fpair += Pij * Fbar;
    a.dv += 0.5 * mj * Pij * vdx * Fbar;
    if (o.conductivity)
      a.dv += mj * conductivity_rate(i.P, s.P[j], i.u, s.u[j], o.alpha_u, rhobar, Fbar * r);
  } else if (o.conductivity) {
    const double rhobar = 0.5 * (i.rho + s.rho[j]);
    a.dv += mj * conductivity_rate(i.P, s.P[j], i.u, s.u[j], o.alpha_u, rhobar, Fbar * r);
  }
  a.ax -= mj * fpair * dx;
  a.ay -= mj * fpair * dy;
  a.az -= mj * fpair * dz;
}

}  // namespace orbita::sph
