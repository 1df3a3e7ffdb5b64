#pragma once
// Per-particle rules that do not depend on the kernel: the viscosity switches and the global
// time step.
#include <algorithm>
#include <cmath>
#include <vector>

#include "orbita/sph/gas_state.hpp"
#include "orbita/sph/options.hpp"

namespace orbita::sph {

// Updates alpha_i after a step of length dt from div v (and its change), per o.av_switch:
//   morris_monaghan (Morris & Monaghan 1997):
//     dalpha/dt = -(alpha - alpha_min)/tau + max(-div v, 0)(alpha_max - alpha), integrated
//     implicitly (unconditionally stable), tau = h/(sigma c), sigma = o.av_decay;
//   cullen_dehnen (Cullen & Dehnen 2010, as in Phantom): shock indicator
//     A = max(-d(div v)/dt, 0), alpha_loc = alpha_max h^2 A/(h^2 A + c^2); alpha jumps up to
//     alpha_loc, otherwise decays towards it on the time scale tau.
// Sets divv_prev = divv for the next call. No-op for switch = none; otherwise s.alpha must be of
// s.size() (std::logic_error if not: the driver sizes it).
void update_viscosity_switch(const SphOptions& o, GasState& s, double dt);
// The same for the active particles only (s.active[i] == 1), each with its own step dt[i].
void update_viscosity_switch(const SphOptions& o, GasState& s, const std::vector<double>& dt);

// Particle i's artificial-viscosity parameter: its own when a switch evolves it, else the
// common SphOptions::alpha (GasState::alpha is then empty).
inline double viscosity_alpha(const SphOptions& o, const GasState& s, std::size_t i) {
  return s.alpha.empty() ? o.alpha : s.alpha[i];
}

// The speed in particle i's Courant step C_cour h_i / v: the largest pair signal speed
// max(c_i, c_j) - beta w_ij seen in the force loop (s.vsig), at least c_i, times max(alpha_i, 1)
// so that a viscosity parameter above 1 shortens the step in proportion, as Phantom does.
inline double courant_signal_speed(const SphOptions& o, const GasState& s, std::size_t i) {
  return std::max(s.vsig[i], s.cs[i]) * std::max(viscosity_alpha(o, s, i), 1.0);
}

// Particle i's stable step: C_cour h / v and C_force sqrt(h / |a|) (Price et al. 2018, eqs. 73-74),
// v = courant_signal_speed (the max(alpha, 1) factor as in Phantom's force routine).
inline double particle_timestep(const SphOptions& o, const GasState& s, std::size_t i) {
  double dt = INFINITY;
  const double vs = courant_signal_speed(o, s, i);
  if (vs > 0) dt = o.integrator.courant * s.h[i] / vs;
  const double a = std::sqrt(s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i] + s.az[i] * s.az[i]);
  if (a > 0) dt = std::min(dt, o.integrator.force_factor * std::sqrt(s.h[i] / a));
  return dt;
}

// min over particles of particle_timestep.
double stable_timestep(const SphOptions& o, const GasState& s);
// The same criterion per particle: dt[i] (resized to s.size()).
void particle_stable_timesteps(const SphOptions& o, const GasState& s, std::vector<double>& dt);

}  // namespace orbita::sph
