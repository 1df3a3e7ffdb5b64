// Toy star breathing mode: period and self-similar state (equations in toy_star.hpp).
#include "orbita/analysis/toy_star.hpp"

#include <cmath>

namespace orbita::analysis {
namespace {

constexpr double kStep = 1e-4;

// One RK4 step of length dt of (A, C) (H follows from C).
void rk4_step(double K, double nu, double dt, double& A, double& C) {
  auto rhs = [&](double a, double c, double& da, double& dc) {
    da = 4 * K * c - nu * nu - a * a;
    dc = -3 * a * c;
  };
  double k1a, k1c, k2a, k2c, k3a, k3c, k4a, k4c;
  rhs(A, C, k1a, k1c);
  rhs(A + 0.5 * dt * k1a, C + 0.5 * dt * k1c, k2a, k2c);
  rhs(A + 0.5 * dt * k2a, C + 0.5 * dt * k2c, k3a, k3c);
  rhs(A + dt * k3a, C + dt * k3c, k4a, k4c);
  A += dt / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
  C += dt / 6 * (k1c + 2 * k2c + 2 * k3c + k4c);
}

}  // namespace

double toy_star_period(double A0, double K, double nu) {
  double A = A0, C = nu * nu / (4 * K), t = 0;
  // Period = time between successive upward crossings of A = 0 (the same estimator as applied
  // to the SPH run; A starts at its maximum A0 > 0).
  double first = -1;
  while (t < 100) {
    const double A_before = A;
    rk4_step(K, nu, kStep, A, C);
    if (A_before < 0 && A >= 0) {
      const double tc = t - kStep * A_before / (A - A_before);
      if (first >= 0) return tc - first;
      first = tc;
    }
    t += kStep;
  }
  return NAN;
}

double ToyStarState::radius() const {
  return C > 0 ? std::sqrt(H / C) : 0.0;
}

ToyStarState toy_star_state(double A0, double K, double nu, double R, double t) {
  const double C0 = nu * nu / (4 * K);
  double A = A0, C = C0;
  // Whole steps of kStep, then one partial step to land on t.
  const auto steps = static_cast<long>(std::floor(t / kStep));
  for (long k = 0; k < steps; ++k) rk4_step(K, nu, kStep, A, C);
  const double rest = t - double(steps) * kStep;
  if (rest > 0) rk4_step(K, nu, rest, A, C);
  return {A, C, C0 * R * R * std::cbrt(C / C0)};
}

}  // namespace orbita::analysis
