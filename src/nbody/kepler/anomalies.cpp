// Mean <-> true anomaly for the three conics (Murray & Dermott 1999, eqs. 2.39-2.52; Barker's
// equation for the parabola).
//   ellipse:   M = E - e sin E,      tan(f/2) = sqrt((1+e)/(1-e)) tan(E/2)
//   hyperbola: M = e sinh H - H,     tan(f/2) = sqrt((e+1)/(e-1)) tanh(H/2)
//   parabola:  M = D + D^3/3,        D = tan(f/2)
#include <algorithm>
#include <cmath>
#include <numbers>

#include "orbita/core/errors.hpp"
#include "orbita/nbody/elements.hpp"

namespace orbita::nbody {

namespace {

constexpr double kPi = std::numbers::pi;

// Newton's method kept inside a bracket [lo, hi] of a monotonic increasing function; falls back to
// bisection whenever a Newton step would leave the bracket. Converges to round-off.
template <class F, class DF>
double safeguarded_newton(F&& func, DF&& dfunc, double x, double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    const double fx = func(x);
    if (fx == 0.0) return x;
    (fx < 0.0 ? lo : hi) = x;
    double xn = x - fx / dfunc(x);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (std::fabs(xn - x) <= 2e-16 * std::max(1.0, std::fabs(x))) return xn;
    x = xn;
  }
  return x;
}

}  // namespace

double true_to_mean_anomaly(double f, double e) {
  if (e < 0.0) throw InputError("true_to_mean_anomaly: negative eccentricity");
  if (e < 1.0) {
    const double E = std::atan2(std::sqrt(1.0 - e * e) * std::sin(f), e + std::cos(f));
    return E - e * std::sin(E);
  }
  if (e > 1.0) {
    const double H = 2.0 * std::atanh(std::sqrt((e - 1.0) / (e + 1.0)) * std::tan(0.5 * f));
    return e * std::sinh(H) - H;
  }
  const double D = std::tan(0.5 * f);
  return D + D * D * D / 3.0;
}

double mean_to_true_anomaly(double M, double e) {
  if (e < 0.0) throw InputError("mean_to_true_anomaly: negative eccentricity");
  if (e < 1.0) {
    M = std::remainder(M, 2.0 * kPi);  // (-pi, pi]
    // E - M = e sin E lies in [-e, e]: a bracket. Starter of Danby (1987).
    const double E0 = M + 0.85 * e * (std::sin(M) >= 0.0 ? 1.0 : -1.0);
    const double E = safeguarded_newton([&](double E) { return E - e * std::sin(E) - M; },
                                        [&](double E) { return 1.0 - e * std::cos(E); },
                                        std::clamp(E0, M - e, M + e), M - e - 1e-300, M + e);
    return 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(0.5 * E),
                            std::sqrt(1.0 - e) * std::cos(0.5 * E));
  }
  if (e > 1.0) {
    // |H| <= asinh(|M| / (e - 1)) because e sinh H - H >= (e - 1) sinh H for H >= 0.
    const double hi = std::asinh(std::fabs(M) / (e - 1.0));
    const double H0 = std::log(2.0 * std::fabs(M) / e + 1.8);
    const double H = safeguarded_newton(
        [&](double H) { return e * std::sinh(H) - H - std::fabs(M); },
        [&](double H) { return e * std::cosh(H) - 1.0; }, std::min(H0, hi), 0.0, hi);
    return (M < 0.0 ? -2.0 : 2.0) *
           std::atan(std::sqrt((e + 1.0) / (e - 1.0)) * std::tanh(0.5 * H));
  }
  // Barker: D + D^3/3 = M solved in closed form, D = w - 1/w, w = cbrt(3M/2 + sqrt(1 + 9M^2/4)).
  const double w = std::cbrt(1.5 * M + std::sqrt(1.0 + 2.25 * M * M));
  return 2.0 * std::atan(w - 1.0 / w);
}

}  // namespace orbita::nbody
