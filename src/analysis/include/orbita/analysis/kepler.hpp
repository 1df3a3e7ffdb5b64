#pragma once
// Two-body (Kepler) motion, independent of the N-body code (the reference of its tests): the
// classical f and g functions in terms of the change of eccentric (hyperbolic) anomaly, in long
// double (64-bit mantissa, ~2000 times finer than double). This is the lecture's form
//   f = 1 + (a/r0)(cos dE - 1),  g = dt + (sin dE - dE)/n,
// with Kepler's equation in difference form (Danby 1992, sec. 6.8)
//   n dt = dE - (e cos E0) sin dE + (e sin E0)(1 - cos dE),
//   e cos E0 = 1 - r0/a,  e sin E0 = r0.v0 / sqrt(mu a),
// and the analogue with hyperbolic functions for a < 0. No universal variables, no Stumpff series.
#include <array>
#include <cmath>

namespace orbita::analysis {

using Vec3L = std::array<long double, 3>;

struct StateL {
  Vec3L r, v;
};

namespace detail {
inline long double ldot(const Vec3L& a, const Vec3L& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Safeguarded Newton on an increasing function with bracket [lo, hi].
template <class F, class DF>
long double ref_solve(F&& f, DF&& df, long double x, long double lo, long double hi) {
  for (int it = 0; it < 500; ++it) {
    const long double fx = f(x);
    if (fx == 0) return x;
    (fx < 0 ? lo : hi) = x;
    long double xn = x - fx / df(x);
    if (!(xn > lo && xn < hi)) xn = 0.5L * (lo + hi);
    if (std::fabs(xn - x) <= 1e-19L * std::fmax(1.0L, std::fabs(x))) return xn;
    x = xn;
  }
  return x;
}

}  // namespace detail

// Position and velocity a time dt after (r0, v0) on the two-body orbit of gravitational
// parameter mu (any conic but the parabola).
inline StateL kepler_propagate(long double mu, const Vec3L& r0v, const Vec3L& v0v, long double dt) {
  const long double r0 = std::sqrt(detail::ldot(r0v, r0v));
  const long double v2 = detail::ldot(v0v, v0v);
  const long double sigma = detail::ldot(r0v, v0v);
  const long double a = 1.0L / (2.0L / r0 - v2 / mu);
  long double f, g, fd, gd;
  if (a > 0) {
    const long double n = std::sqrt(mu / (a * a * a));
    const long double ec = 1.0L - r0 / a, es = sigma / std::sqrt(mu * a);
    const long double twopi = 6.283185307179586476925286766559L;
    const long double M = n * dt;
    const long double turns = std::floor(M / twopi + 0.5L);  // whole revolutions change nothing
    const long double Mr = M - turns * twopi;
    const long double e = std::sqrt(ec * ec + es * es);
    auto K = [&](long double x) { return x - ec * std::sin(x) + es * (1.0L - std::cos(x)) - Mr; };
    auto dK = [&](long double x) { return 1.0L - ec * std::cos(x) + es * std::sin(x); };
    const long double dE = detail::ref_solve(K, dK, Mr, Mr - 2 * e - 1e-30L, Mr + 2 * e + 1e-30L);
    const long double r = a * (1.0L - ec * std::cos(dE) + es * std::sin(dE));
    f = 1.0L + (a / r0) * (std::cos(dE) - 1.0L);
    g = (Mr + std::sin(dE) - dE) / n;
    fd = -std::sqrt(mu * a) * std::sin(dE) / (r * r0);
    gd = 1.0L + (a / r) * (std::cos(dE) - 1.0L);
  } else {
    const long double n = std::sqrt(mu / (-a * a * a));
    const long double ec = 1.0L - r0 / a, es = sigma / std::sqrt(-mu * a);
    const long double M = n * dt;
    auto K = [&](long double x) { return -x + ec * std::sinh(x) + es * (std::cosh(x) - 1.0L) - M; };
    auto dK = [&](long double x) { return -1.0L + ec * std::cosh(x) + es * std::sinh(x); };
    long double lo = -1.0L, hi = 1.0L;
    while (K(hi) < 0) hi *= 2;
    while (K(lo) > 0) lo *= 2;
    const long double dH = detail::ref_solve(K, dK, 0.5L * (lo + hi), lo, hi);
    const long double r = a * (1.0L - ec * std::cosh(dH) - es * std::sinh(dH));
    f = 1.0L - (a / r0) * (1.0L - std::cosh(dH));
    g = dt - (std::sinh(dH) - dH) / n;
    fd = -std::sqrt(-mu * a) * std::sinh(dH) / (r * r0);
    gd = 1.0L - (a / r) * (1.0L - std::cosh(dH));
  }
  StateL s;
  for (int c = 0; c < 3; ++c) {
    s.r[c] = f * r0v[c] + g * v0v[c];
    s.v[c] = fd * r0v[c] + gd * v0v[c];
  }
  return s;
}

}  // namespace orbita::analysis
