#pragma once
// Collisionless galaxy components sampled for the render tests (G = 1): a Hernquist sphere
//   rho(r) = M a / (2 pi r (r + a)^3),  M(<r) = M r^2 / (r + a)^2,  phi = -M / (r + a),
// and an exponential disc  Sigma(R) = M / (2 pi R_d^2) exp(-R / R_d)  with a sech^2(z / z_0)
// vertical profile, on circular orbits in the enclosed mass of its own and any extra mass.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "orbita/core/collisionless.hpp"

namespace orbita::test_support {

// Radii beyond r_max = cut x a are not drawn: each of the n particles carries M u_max / n, so
// M(<r) is exact in expectation below the cut. Potentials hold the analytic phi.
inline CollisionlessParticles hernquist_sphere(std::size_t n, double M, double a,
                                               std::uint64_t seed, double cut = 100,
                                               std::uint64_t first_id = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), u11(-1.0, 1.0);
  const double u_max = (cut / (cut + 1)) * (cut / (cut + 1));
  CollisionlessParticles p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::sqrt(u_max * u01(rng));
    const double r = a * s / (1 - s);
    const double cz = u11(rng), ph = std::numbers::pi * u11(rng), sz = std::sqrt(1 - cz * cz);
    p.id[i] = first_id + i;
    p.x[i] = r * sz * std::cos(ph), p.y[i] = r * sz * std::sin(ph), p.z[i] = r * cz;
    p.m[i] = M * u_max / double(n);
    p.eps[i] = 0.01 * a;
    p.phi[i] = -M / (r + a);
  }
  return p;
}

// R / R_d is Gamma(2, 1) distributed (the sum of two unit exponentials); z = z_0 atanh(2u - 1).
// Velocities: circular speed sqrt((M_disc(<R) + extra(R)) / R), M_disc(<R) the disc's own
// cylindrical enclosed mass.
template <class ExtraMass>
CollisionlessParticles exponential_disc(std::size_t n, double M, double Rd, double z0,
                                        std::uint64_t seed, ExtraMass extra,
                                        std::uint64_t first_id = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), u11(-1.0, 1.0);
  CollisionlessParticles p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double R = -Rd * std::log((1 - u01(rng)) * (1 - u01(rng)));
    const double ph = std::numbers::pi * u11(rng);
    const double z = z0 * std::atanh(std::clamp(u11(rng), -0.999999, 0.999999));
    const double x = R / Rd, m_in = M * (1 - (1 + x) * std::exp(-x));
    const double v = std::sqrt(std::max(0.0, (m_in + extra(R)) / std::max(R, 1e-9 * Rd)));
    p.id[i] = first_id + i;
    p.x[i] = R * std::cos(ph), p.y[i] = R * std::sin(ph), p.z[i] = z;
    p.vx[i] = -v * std::sin(ph), p.vy[i] = v * std::cos(ph);
    p.m[i] = M / double(n);
    p.eps[i] = 0.05 * Rd;
  }
  return p;
}

inline CollisionlessParticles exponential_disc(std::size_t n, double M, double Rd, double z0,
                                               std::uint64_t seed) {
  return exponential_disc(n, M, Rd, z0, seed, [](double) { return 0.0; });
}

inline double exponential_disc_sigma(double R, double M, double Rd) {
  return M / (2 * std::numbers::pi * Rd * Rd) * std::exp(-R / Rd);
}

}  // namespace orbita::test_support
