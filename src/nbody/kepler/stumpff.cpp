// Stumpff functions c_k(z), k = 0..3 (Stumpff 1959; Danby 1992, sec. 6.9).
//   c_k(z) = sum_{j>=0} (-z)^j / (k + 2j)!,    c_k(z) = 1/k! - z c_{k+2}(z).
// For z > 0 (ellipse) with x = sqrt(z): c0 = cos x, c1 = sin x / x, c2 = (1 - cos x)/z,
// c3 = (x - sin x)/x^3; for z < 0 the hyperbolic analogues. Near z = 0 the closed forms cancel, so
// the series is summed instead (|z| < 1: the 12th term is below 1e-24, far under round-off).
#include <cmath>

#include "orbita/nbody/kepler.hpp"

namespace orbita::nbody {

namespace {

constexpr double kSeriesLimit = 1.0;  // |z| below which the series is used
constexpr int kSeriesTerms = 12;

// c_k(z) by Horner's rule on 1/k! (1 - z/((k+1)(k+2)) (1 - z/((k+3)(k+4)) (...))).
double series(int k, double z) {
  double s = 1.0;
  for (int j = kSeriesTerms; j >= 1; --j) {
    const double a = k + 2 * j - 1, b = k + 2 * j;
    s = 1.0 - z / (a * b) * s;
  }
  double fact = 1.0;
  for (int i = 2; i <= k; ++i) fact *= i;
  return s / fact;
}

}  // namespace

Stumpff stumpff(double z) {
  Stumpff c{};
  if (std::fabs(z) < kSeriesLimit) {
    c.c3 = series(3, z);
    c.c2 = series(2, z);
    c.c1 = 1.0 - z * c.c3;
    c.c0 = 1.0 - z * c.c2;
  } else if (z > 0.0) {
    const double x = std::sqrt(z);
    const double sh = std::sin(0.5 * x);
    c.c0 = std::cos(x);
    c.c1 = std::sin(x) / x;
    c.c2 = 2.0 * sh * sh / z;  // (1 - cos x)/z without cancellation
    c.c3 = (1.0 - c.c1) / z;
  } else {
    const double x = std::sqrt(-z);
    const double sh = std::sinh(0.5 * x);
    c.c0 = std::cosh(x);
    c.c1 = std::sinh(x) / x;
    c.c2 = -2.0 * sh * sh / z;  // (cosh x - 1)/x^2
    c.c3 = (1.0 - c.c1) / z;    // (sinh x - x)/x^3
  }
  return c;
}

}  // namespace orbita::nbody
