#include "orbita/sph/external.hpp"

#include <cmath>

namespace orbita::sph {

void add_external_acceleration(const SphOptions& o, GasState& s) {
  const std::size_t n = s.size();
  if (o.external == ExternalType::point_mass) {
    const double M = o.external_mass, e2 = o.external_softening * o.external_softening;
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.active[i]) continue;
      const double r2 = s.x[i] * s.x[i] + s.y[i] * s.y[i] + s.z[i] * s.z[i] + e2;
      const double f = -M / (r2 * std::sqrt(r2));
      s.ax[i] += f * s.x[i];
      s.ay[i] += f * s.y[i];
      s.az[i] += f * s.z[i];
    }
  } else if (o.external == ExternalType::harmonic) {
    const double nu2 = o.external_nu * o.external_nu;
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.active[i]) continue;
      s.ax[i] -= nu2 * s.x[i];
      s.ay[i] -= nu2 * s.y[i];
      s.az[i] -= nu2 * s.z[i];
    }
  }
}

double external_potential_energy(const SphOptions& o, const GasState& s) {
  double E = 0;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double r2 = s.x[i] * s.x[i] + s.y[i] * s.y[i] + s.z[i] * s.z[i];
    if (o.external == ExternalType::point_mass)
      E -= o.external_mass * s.m[i] / std::sqrt(r2 + o.external_softening * o.external_softening);
    else if (o.external == ExternalType::harmonic)
      E += 0.5 * o.external_nu * o.external_nu * r2 * s.m[i];
  }
  return E;
}

}  // namespace orbita::sph
