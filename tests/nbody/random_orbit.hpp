#pragma once
// Random Kepler orbits about mu = 1 for the drift tests (test_kepler.cpp, test_kepler_batch.cpp):
// a = 10^-1 .. 10^1; elliptic e in [0, 0.9999) with a fifth of the draws moved into the last 1e-3
// below 0.9999, or hyperbolic e in (1, 10] dense near 1 (true anomaly within 0.9 of the
// asymptote); any orientation and phase.
#include <cmath>
#include <numbers>
#include <random>

#include "orbita/nbody/elements.hpp"

namespace orbita::nbody::test {

struct RandomOrbit {
  StateVector s;
  double period;  // 2 pi |a|^(3/2)
};

inline RandomOrbit random_orbit(std::mt19937_64& rng, bool hyperbolic) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Elements el;
  const double scale = std::pow(10.0, -1.0 + 2.0 * U(rng));
  if (hyperbolic) {
    el.e = 1.0 + 9.0 * std::pow(U(rng), 2.0) + 1e-6;  // dense near e = 1, up to e = 10
    el.a = -scale;
    el.f = (2.0 * U(rng) - 1.0) * 0.9 * std::acos(-1.0 / el.e);
  } else {
    el.e = 0.9999 * U(rng);
    if (U(rng) < 0.2) el.e = 0.9999 - 1e-3 * U(rng);  // extra weight on e -> 1
    el.a = scale;
    el.f = 2.0 * std::numbers::pi * U(rng);
  }
  el.inc = std::numbers::pi * U(rng);
  el.Omega = 2.0 * std::numbers::pi * U(rng);
  el.omega = 2.0 * std::numbers::pi * U(rng);
  return {elements_to_cartesian(1.0, el), 2.0 * std::numbers::pi * std::pow(std::fabs(el.a), 1.5)};
}

}  // namespace orbita::nbody::test
