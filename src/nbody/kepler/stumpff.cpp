// Stumpff functions c_k(z), k = 0..3 (Stumpff 1959; Danby 1992, sec. 6.9).
//   c_k(z) = sum_{j>=0} (-z)^j / (k + 2j)!,    c_k(z) = 1/k! - z c_{k+2}(z).
// For z > 0 (ellipse) with x = sqrt(z): c0 = cos x, c1 = sin x / x, c2 = (1 - cos x)/z,
// c3 = (x - sin x)/x^3; for z < 0 the hyperbolic analogues. The closed forms of c3 cancel for small
// |x| (1 - sin x / x), so the series is summed for -16 < z < 4: there its terms never exceed the
// result by more than a factor of two (for z < 0 all terms are positive), so it is accurate to
// about one ulp; the number of terms is chosen so that the first one dropped is below 1e-17.
#include <array>
#include <cmath>

#include "orbita/nbody/kepler.hpp"

namespace orbita::nbody {

namespace {

constexpr int kMaxTerms = 20;

// 1/n! for n = 0 .. 2 kMaxTerms + 3.
constexpr std::array<double, 2 * kMaxTerms + 4> inverse_factorials() {
  std::array<double, 2 * kMaxTerms + 4> f{};
  double v = 1.0;
  for (int n = 0; n < static_cast<int>(f.size()); ++n) {
    if (n > 0) v /= n;
    f[n] = v;
  }
  return f;
}
constexpr auto kInvFact = inverse_factorials();

int terms_for(double az) {
  if (az < 0.1) return 7;
  if (az < 1.0) return 11;
  if (az < 4.0) return 14;
  return kMaxTerms;
}

// c_2 and c_3: sum_{j < terms} (-z)^j / (k + 2j)! by Horner's rule, both chains in one loop.
void series23(double z, int terms, double& c2, double& c3) {
  double s2 = kInvFact[2 + 2 * (terms - 1)], s3 = kInvFact[3 + 2 * (terms - 1)];
  for (int j = terms - 2; j >= 0; --j) {
    s2 = kInvFact[2 + 2 * j] - z * s2;
    s3 = kInvFact[3 + 2 * j] - z * s3;
  }
  c2 = s2;
  c3 = s3;
}

}  // namespace

Stumpff stumpff(double z) {
  Stumpff c{};
  if (z > -16.0 && z < 4.0) {
    series23(z, terms_for(std::fabs(z)), c.c2, c.c3);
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
