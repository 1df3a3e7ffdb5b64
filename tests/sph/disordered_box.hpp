#pragma once
// Shared SPH test fixture: a periodic close-packed box with every particle displaced by up to a
// quarter spacing, random velocities and u = 1 + 0.5 sin(2 pi x), so that every neighbourhood
// differs (rho, h, Omega vary per particle) and every force term is active and unbalanced.
// Also the net-force measure of momentum conservation.
#include <cmath>
#include <random>

#include "orbita/core/vec3.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph::test {

inline InitialConditions disordered_box(const SphOptions& o, double n, unsigned seed) {
  UniformParams p;
  p.n_particles = n;
  InitialConditions ic = uniform_setup(p, o);
  std::mt19937 rng(seed);
  const double dx = std::cbrt(1.0 / static_cast<double>(ic.gas.size()));
  std::uniform_real_distribution<double> d(-0.25 * dx, 0.25 * dx), v(-0.3, 0.3);
  GasState& g = ic.gas;
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.x[i] = ic.box.wrap(0, g.x[i] + d(rng));
    g.y[i] = ic.box.wrap(1, g.y[i] + d(rng));
    g.z[i] = ic.box.wrap(2, g.z[i] + d(rng));
    g.vx[i] = v(rng);
    g.vy[i] = v(rng);
    g.vz[i] = v(rng);
    g.u[i] = 1.0 + 0.5 * std::sin(2 * M_PI * g.x[i]);
  }
  return ic;
}

// |sum_i m_i a_i| / sum_i |m_i a_i|: zero to round-off for an antisymmetric pair force.
inline double net_force_fraction(const GasState& g) {
  Vec3 F = Vec3::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 f = g.m[i] * Vec3(g.ax[i], g.ay[i], g.az[i]);
    F += f;
    scale += f.norm();
  }
  return F.norm() / scale;
}

}  // namespace orbita::sph::test
