// Conserved quantities of the N-body Hamiltonian (for diagnostics and tests).
#include <cmath>

#include "orbita/nbody/gravity.hpp"

namespace orbita::nbody {

double total_energy(const PointMasses& b, double G) {
  double T = 0.0, U = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    T += 0.5 * b.mass[i] * b.vel[i].squaredNorm();
    for (std::size_t j = i + 1; j < b.size(); ++j)
      if (b.mass[i] > 0.0 && b.mass[j] > 0.0)
        U -= G * b.mass[i] * b.mass[j] / (b.pos[i] - b.pos[j]).norm();
  }
  return T + U;
}

Vec3 total_momentum(const PointMasses& b) {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < b.size(); ++i) p += b.mass[i] * b.vel[i];
  return p;
}

Vec3 total_angular_momentum(const PointMasses& b) {
  Vec3 L = Vec3::Zero();
  for (std::size_t i = 0; i < b.size(); ++i) L += b.mass[i] * b.pos[i].cross(b.vel[i]);
  return L;
}

}  // namespace orbita::nbody
