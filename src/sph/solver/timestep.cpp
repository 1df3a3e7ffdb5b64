#include "orbita/sph/timestep.hpp"

#include <algorithm>
#include <cmath>

namespace orbita::sph {

namespace {

// One particle's switch update over its step dt (equations in timestep.hpp).
void update_alpha(const SphOptions& o, GasState& s, std::size_t i, double dt) {
  const double tau = s.h[i] / (o.av_decay * std::max(s.cs[i], 1e-30));
  if (o.av_switch == ViscositySwitch::morris_monaghan) {
    const double S = std::max(-s.divv[i], 0.0);
    s.alpha[i] =
        (s.alpha[i] + dt * (S * o.alpha_max + o.alpha_min / tau)) / (1.0 + dt * (1.0 / tau + S));
  } else {
    const double A = std::max(-(s.divv[i] - s.divv_prev[i]) / dt, 0.0);
    const double h2A = s.h[i] * s.h[i] * A;
    const double loc = o.alpha_max * h2A / (h2A + s.cs[i] * s.cs[i] + 1e-300);
    const double target = std::max(loc, o.alpha_min);
    s.alpha[i] =
        s.alpha[i] < target ? target : target + (s.alpha[i] - target) * std::exp(-dt / tau);
  }
  s.divv_prev[i] = s.divv[i];
}

// C_cour h / (max(v_sig, c) max(alpha, 1)) and C_force sqrt(h / |a|) (Price et al. 2018,
// eqs. 73-74; the max(alpha, 1) factor as in Phantom's force routine).
double particle_dt(const SphOptions& o, const GasState& s, std::size_t i) {
  double dt = INFINITY;
  const double vs = courant_signal_speed(s, i);
  if (vs > 0) dt = o.courant * s.h[i] / vs;
  const double a = std::sqrt(s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i] + s.az[i] * s.az[i]);
  if (a > 0) dt = std::min(dt, o.force_factor * std::sqrt(s.h[i] / a));
  return dt;
}

}  // namespace

void update_viscosity_switch(const SphOptions& o, GasState& s, double dt) {
  if (o.av_switch == ViscositySwitch::none || dt <= 0) return;
  for (std::size_t i = 0; i < s.size(); ++i) update_alpha(o, s, i, dt);
}

void update_viscosity_switch(const SphOptions& o, GasState& s, const std::vector<double>& dt) {
  if (o.av_switch == ViscositySwitch::none) return;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.active[i] && dt[i] > 0) update_alpha(o, s, i, dt[i]);
}

double stable_timestep(const SphOptions& o, const GasState& s) {
  double dt = INFINITY;
  const std::size_t n = s.size();
#pragma omp parallel for reduction(min : dt) if (n > 4000)
  for (std::size_t i = 0; i < n; ++i) dt = std::min(dt, particle_dt(o, s, i));
  return dt;
}

void particle_stable_timesteps(const SphOptions& o, const GasState& s, std::vector<double>& dt) {
  const std::size_t n = s.size();
  dt.resize(n);
  for (std::size_t i = 0; i < n; ++i) dt[i] = particle_dt(o, s, i);
}

}  // namespace orbita::sph
