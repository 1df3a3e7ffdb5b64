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
  const double vsig = ci + cj - beta * w;
  return w < 0.0 ? -0.5 * alpha_ij * vsig * w / rho_mean : 0.0;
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
// The fields of neighbour j that the pair terms read.
struct PairNeighbour {
  double m, h, vx, vy, vz, pterm, c, rho, alpha, P, u;
};
struct PairSwitches {
  bool lecture, viscosity, conductivity;
  double beta, alpha_u;
};
// What neighbour j adds to the sums of i: a_i -= m_j fpair r_ij, du (the m_j v_ij . grad W(h_i)
// sum, for du/dt and div v), dv (the dissipative du/dt) and the pair signal speed.
struct PairTerms {
  double fpair, du, dv, vsig;
};

// The terms of neighbour j at separation (dx, dy, dz), |r_ij|^2 = r2 > 0. pterm is
// P/(Omega rho^2) (symmetric form) or P/rho (the lecture's form).
// Symmetric momentum and energy equations (Price 2012, eqs. 35 and 37):
//   dv_i/dt = -sum_j m_j [P_i/(Omega_i rho_i^2) grad_i W(h_i) + P_j/(Omega_j rho_j^2) grad_i
//   W(h_j)] du_i/dt = P_i/(Omega_i rho_i^2) sum_j m_j v_ij . grad_i W(h_i)
// plus artificial viscosity and conductivity with the mean kernel gradient. The lecture's form:
//   dv_i/dt = -(1/rho_i) sum_j m_j (P_j/rho_j) grad_i W(h_i).
// No branch depends on the pair (the kernel's pieces and the approach test are selects, the
// switches template parameters: a select on a run-time flag stops GCC's vectoriser), so a loop
// over the neighbours vectorises (force_scratch.hpp). Lect, Visc and Cond are o.lecture,
// o.viscosity and o.conductivity. Without per-particle alpha every alpha_j is alpha_i, and
// 0.5 (a + a) = a exactly.
template <class Kern, bool Lect, bool Visc, bool Cond>
inline PairTerms pair_terms(const PairParticle& i, const PairNeighbour& j, double dx, double dy,
                            double dz, double r2, const PairSwitches& o) {
  const double r = std::sqrt(r2);
  const double Fi = Kern::grad_factor(r, i.h);
  const double Fj = Kern::grad_factor(r, j.h);
  const double vdx = (i.vx - j.vx) * dx + (i.vy - j.vy) * dy + (i.vz - j.vz) * dz;
  PairTerms t;
  if constexpr (Lect)
    t.fpair = j.pterm / i.rho * Fi;
  else
    t.fpair = i.pterm * Fi + j.pterm * Fj;
  t.du = j.m * vdx * Fi;
  t.dv = 0.0;
  const double Fbar = 0.5 * (Fi + Fj);
  const double w = vdx / r;
  t.vsig = signal_speed(w, i.c, j.c, o.beta);
  if constexpr (Visc || Cond) {
    const double rhobar = 0.5 * (i.rho + j.rho);
    if constexpr (Visc) {
      const double alpha_ij = 0.5 * (i.alpha + j.alpha);
      const double Pij = viscous_pi(w, i.c, j.c, alpha_ij, o.beta, rhobar);
      t.fpair += Pij * Fbar;
      t.dv += 0.5 * j.m * Pij * vdx * Fbar;
    }
    if constexpr (Cond)
      t.dv += j.m * conductivity_rate(i.P, j.P, i.u, j.u, o.alpha_u, rhobar, Fbar * r);
  }
  return t;
}

}  // namespace orbita::sph
