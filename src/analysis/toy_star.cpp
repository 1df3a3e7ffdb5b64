// Toy star breathing-mode period (equations in toy_star.hpp).
#include "orbita/analysis/toy_star.hpp"

#include <cmath>

namespace orbita::analysis {

double toy_star_period(double A0, double K, double nu) {
  double A = A0, C = nu * nu / (4 * K), t = 0;
  const double dt = 1e-4;
  auto rhs = [&](double a, double c, double& da, double& dc) {
    da = 4 * K * c - nu * nu - a * a;
    dc = -3 * a * c;
  };
  // Period = time between successive upward crossings of A = 0 (the same estimator as applied
  // to the SPH run; A starts at its maximum A0 > 0).
  double first = -1;
  while (t < 100) {
    double k1a, k1c, k2a, k2c, k3a, k3c, k4a, k4c;
    rhs(A, C, k1a, k1c);
    rhs(A + 0.5 * dt * k1a, C + 0.5 * dt * k1c, k2a, k2c);
    rhs(A + 0.5 * dt * k2a, C + 0.5 * dt * k2c, k3a, k3c);
    rhs(A + dt * k3a, C + dt * k3c, k4a, k4c);
    const double An = A + dt / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    C += dt / 6 * (k1c + 2 * k2c + 2 * k3c + k4c);
    if (A < 0 && An >= 0) {
      const double tc = t - dt * A / (An - A);
      if (first >= 0) return tc - first;
      first = tc;
    }
    A = An;
    t += dt;
  }
  return NAN;
}

}  // namespace orbita::analysis
