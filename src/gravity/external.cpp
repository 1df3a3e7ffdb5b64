#include "orbita/gravity/external.hpp"

#include <cmath>

namespace orbita::gravity {

void ExternalPotential::accelerate(double x, double y, double z, double& ax, double& ay,
                                   double& az) const {
  if (type == ExternalType::point_mass) {
    const double r2 = x * x + y * y + z * z + softening * softening;
    const double f = -mass / (r2 * std::sqrt(r2));
    ax += f * x;
    ay += f * y;
    az += f * z;
  } else if (type == ExternalType::harmonic) {
    const double nu2 = nu * nu;
    ax -= nu2 * x;
    ay -= nu2 * y;
    az -= nu2 * z;
  }
}

double ExternalPotential::energy(double m, double x, double y, double z) const {
  const double r2 = x * x + y * y + z * z;
  if (type == ExternalType::point_mass) return -mass * m / std::sqrt(r2 + softening * softening);
  if (type == ExternalType::harmonic) return 0.5 * nu * nu * r2 * m;
  return 0.0;
}

}  // namespace orbita::gravity
