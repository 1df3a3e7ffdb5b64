#include "timestep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

// A switch evolves GasState::alpha, which its owner sized.
void check_alpha(const GasState& s) {
  if (s.alpha.size() != s.size())
    throw std::logic_error("viscosity switch: GasState::alpha holds " +
                           std::to_string(s.alpha.size()) + " values for " +
                           std::to_string(s.size()) + " particles");
}

}  // namespace

void update_viscosity_switch(const SphOptions& o, GasState& s, double dt) {
  if (o.av_switch == ViscositySwitch::none || dt <= 0) return;
  check_alpha(s);
  for (std::size_t i = 0; i < s.size(); ++i) update_alpha(o, s, i, dt);
}

void update_viscosity_switch(const SphOptions& o, GasState& s, const std::vector<double>& dt) {
  if (o.av_switch == ViscositySwitch::none) return;
  check_alpha(s);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.active[i] && dt[i] > 0) update_alpha(o, s, i, dt[i]);
}

double stable_timestep(const SphOptions& o, const GasState& s) {
  double dt = INFINITY;
  const std::size_t n = s.size();
#pragma omp parallel for reduction(min : dt) if (n > 4000)
  for (std::size_t i = 0; i < n; ++i) dt = std::min(dt, particle_timestep(o, s, i));
  return dt;
}

void particle_stable_timesteps(const SphOptions& o, const GasState& s, std::vector<double>& dt) {
  const std::size_t n = s.size();
  dt.resize(n);
  for (std::size_t i = 0; i < n; ++i) dt[i] = particle_timestep(o, s, i);
}

}  // namespace orbita::sph
