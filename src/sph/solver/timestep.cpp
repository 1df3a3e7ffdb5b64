#include "orbita/sph/timestep.hpp"

#include <algorithm>
#include <cmath>

namespace orbita::sph {

void update_viscosity_switch(const SphOptions& o, GasState& s, double dt) {
  if (o.av_switch == ViscositySwitch::none || dt <= 0) return;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = s.h[i] / (o.av_decay * std::max(s.cs[i], 1e-30));
    if (o.av_switch == ViscositySwitch::morris_monaghan) {
      const double S = std::max(-s.divv[i], 0.0);
      s.alpha[i] = (s.alpha[i] + dt * (S * o.alpha_max + o.alpha_min / tau)) /
                   (1.0 + dt * (1.0 / tau + S));
    } else {
      const double A = std::max(-(s.divv[i] - s.divv_prev[i]) / dt, 0.0);
      const double h2A = s.h[i] * s.h[i] * A;
      const double loc = o.alpha_max * h2A / (h2A + s.cs[i] * s.cs[i] + 1e-300);
      const double target = std::max(loc, o.alpha_min);
      s.alpha[i] = s.alpha[i] < target ? target
                                       : target + (s.alpha[i] - target) * std::exp(-dt / tau);
    }
    s.divv_prev[i] = s.divv[i];
  }
}

double stable_timestep(const SphOptions& o, const GasState& s) {
  double dt = INFINITY;
  const std::size_t n = s.size();
#pragma omp parallel for reduction(min : dt) if (n > 4000)
  for (std::size_t i = 0; i < n; ++i) {
    const double vs = std::max(s.vsig[i], s.cs[i]);
    if (vs > 0) dt = std::min(dt, o.courant * s.h[i] / vs);
    const double a = std::sqrt(s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i] + s.az[i] * s.az[i]);
    if (a > 0) dt = std::min(dt, o.force_factor * std::sqrt(s.h[i] / a));
  }
  return dt;
}

}  // namespace orbita::sph
