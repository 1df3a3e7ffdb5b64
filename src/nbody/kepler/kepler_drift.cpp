// Universal-variable solution of the two-body problem (Danby 1992, sec. 6.9; Wisdom & Hernandez
// 2015, MNRAS 453, 3015). With beta = 2 mu / r0 - v0^2 (= mu / a), eta0 = r0 . v0,
// zeta0 = mu - beta r0 and the G-functions G_k(s) = s^k c_k(beta s^2), the universal Kepler
// equation for the universal anomaly s is
//     F(s) = r0 G1 + eta0 G2 + mu G3 - dt = 0,   F'(s) = r(s) = r0 G0 + eta0 G1 + mu G2 > 0,
//     F''(s) = eta0 G0 + zeta0 G1,
// and the Lagrange coefficients are
//     f = 1 - mu G2 / r0,  g = r0 G1 + eta0 G2 (= dt - mu G3),
//     fdot = -mu G1 / (r r0),  gdot = 1 - mu G2 / r.
// F is monotonic, so after Laguerre-Conway iterations (Conway 1986, CeMec 39, 199) fail a
// bisection on a bracket always converges. Elliptic drifts are first reduced modulo the period.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "orbita/core/errors.hpp"
#include "orbita/nbody/kepler.hpp"

namespace orbita::nbody {

namespace {

constexpr int kLaguerreIterations = 40;
constexpr int kBisectionIterations = 400;
constexpr double kLaguerreOrder = 5.0;  // Conway's n

struct Orbit {
  double r0, eta0, zeta0, beta, mu;
};

struct GFunctions {
  double G0, G1, G2, G3;
};

GFunctions gfunctions(double beta, double s) {
  const Stumpff c = stumpff(beta * s * s);
  return {c.c0, s * c.c1, s * s * c.c2, s * s * s * c.c3};
}

double kepler_residual(const Orbit& o, const GFunctions& G, double dt) {
  return o.r0 * G.G1 + o.eta0 * G.G2 + o.mu * G.G3 - dt;
}

// First guess of s. Short drifts: series inversion of dt = r0 s + eta0 s^2/2 + zeta0 s^3/6.
// Longer ones: the change of eccentric (hyperbolic) anomaly from Danby's starter for Kepler's
// equation, divided by sqrt(|beta|) (s = dE / sqrt(beta)); near-parabolic: the cubic's leading
// term.
double first_guess(const Orbit& o, double dt) {
  // Short drift: |dt| < tau / 2 with tau = r0^(3/2) / sqrt(mu) the local dynamical time
  // (compared squared, no square root).
  if (4.0 * dt * dt * o.mu < o.r0 * o.r0 * o.r0) {
    const double inv_r0 = 1.0 / o.r0;
    const double u = dt * inv_r0;
    const double A = 0.5 * o.eta0 * inv_r0, B = o.zeta0 * inv_r0 / 6.0;
    return u * (1.0 - A * u + (2.0 * A * A - B) * u * u);
  }
  const double ecosE = 1.0 - o.r0 * o.beta / o.mu;
  if (std::fabs(o.beta) * o.r0 / o.mu < 1e-6) return std::cbrt(6.0 * dt / o.mu);
  const double sq = std::sqrt(std::fabs(o.beta));
  const double esinE = o.eta0 * sq / o.mu;
  const double n = std::fabs(o.beta) * sq / o.mu;
  if (o.beta > 0.0) {
    const double e = std::hypot(ecosE, esinE);
    const double E0 = std::atan2(esinE, ecosE);
    const double M = E0 - esinE + n * dt;
    const double E1 = M + 0.85 * e * (std::sin(M) >= 0.0 ? 1.0 : -1.0);
    return (E1 - E0) / sq;
  }
  const double e = std::sqrt(std::max(ecosE * ecosE - esinE * esinE, 1e-300));
  const double H0 = std::asinh(esinE / e);
  const double M = esinE - H0 + n * dt;
  const double H1 = (M >= 0.0 ? 1.0 : -1.0) * std::log(2.0 * std::fabs(M) / e + 1.8);
  return (H1 - H0) / sq;
}

// Bisection on F (monotonic increasing in s) after bracketing the root.
double bisect(const Orbit& o, double dt, double s_hint) {
  double lo, hi;
  if (o.beta > 0.0) {
    const double s_period = 2.0 * std::numbers::pi / std::sqrt(o.beta);
    lo = -s_period;
    hi = s_period;
  } else {
    double span = std::max(std::fabs(s_hint), std::fabs(dt) / o.r0);
    if (!(span > 0.0) || !std::isfinite(span)) span = 1.0;
    lo = dt > 0.0 ? 0.0 : -span;
    hi = dt > 0.0 ? span : 0.0;
    for (int i = 0; i < 2000 && kepler_residual(o, gfunctions(o.beta, hi), dt) < 0.0; ++i) {
      lo = hi;
      hi *= 2.0;
    }
    for (int i = 0; i < 2000 && kepler_residual(o, gfunctions(o.beta, lo), dt) > 0.0; ++i) {
      hi = lo;
      lo *= 2.0;
    }
  }
  for (int i = 0; i < kBisectionIterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (kepler_residual(o, gfunctions(o.beta, mid), dt) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Starting far along a hyperbola (|H0| large) the terms of F cancel (r0 G1 and eta0 G2 grow like
// e^|H0| while dt does not), and a residual-based solve loses digits. There the absolute
// hyperbolic Kepler equation M = e sinh H - H is well conditioned: solve it for H1 and take
// s = (H1 - H0) / sqrt(-beta). Returns NaN if the start is not far out (|H0| < 1).
double far_hyperbolic(const Orbit& o, double dt, double h2) {
  const double sq = std::sqrt(-o.beta);
  const double e = std::sqrt(1.0 - h2 * o.beta / (o.mu * o.mu));  // from e^2 = 1 + 2 E h^2 / mu^2
  const double esinhH0 = o.eta0 * sq / o.mu;
  const double H0 = std::asinh(esinhH0 / e);
  if (std::fabs(H0) < 1.0) return std::nan("");
  const double M = esinhH0 - H0 + (-o.beta) * sq / o.mu * dt;
  const double aM = std::fabs(M);
  double lo = 0.0, hi = std::asinh(aM / std::max(e - 1.0, 1e-300)) + 1.0;
  double H = std::min(std::log(2.0 * aM / e + 1.8), hi);
  for (int it = 0; it < 200; ++it) {
    const double F = e * std::sinh(H) - H - aM;
    (F < 0.0 ? lo : hi) = H;
    double Hn = H - F / (e * std::cosh(H) - 1.0);
    if (!(Hn > lo && Hn < hi)) Hn = 0.5 * (lo + hi);
    const bool done = std::fabs(Hn - H) <= 4e-16 * std::max(1.0, std::fabs(H));
    H = Hn;
    if (done) break;
  }
  return ((M < 0.0 ? -H : H) - H0) / sq;
}

double solve_universal(const Orbit& o, double dt, double h2) {
  double s = first_guess(o, dt);
  if (o.beta < 0.0) {
    const double far = far_hyperbolic(o, dt, h2);
    if (std::isfinite(far)) return far;
  }
  if (!std::isfinite(s)) s = dt / o.r0;
  const double n = kLaguerreOrder;
  for (int it = 0; it < kLaguerreIterations; ++it) {
    const GFunctions G = gfunctions(o.beta, s);
    const double F = kepler_residual(o, G, dt);
    const double Fp = o.r0 * G.G0 + o.eta0 * G.G1 + o.mu * G.G2;
    const double Fpp = o.eta0 * G.G0 + o.zeta0 * G.G1;
    const double root =
        std::sqrt(std::fabs((n - 1.0) * (n - 1.0) * Fp * Fp - n * (n - 1.0) * F * Fpp));
    const double ds = -n * F / (Fp + (Fp >= 0.0 ? root : -root));
    if (!std::isfinite(ds)) break;
    s += ds;
    // Laguerre-Conway converges cubically: once a correction is below 2e-6 |s| the next would be
    // ~1e-17 |s|, below round-off, so s is final (the random-case test checks this).
    if (std::fabs(ds) <= 2e-6 * std::fabs(s) || ds == 0.0) return s;
  }
  return bisect(o, dt, s);
}

// f - 1, g, fdot, gdot - 1 (increments, so that short drifts keep full relative precision).
FG kepler_increments(double mu, const Vec3& r0v, const Vec3& v0v, double dt) {
  Orbit o{};
  o.mu = mu;
  o.r0 = r0v.norm();
  o.eta0 = r0v.dot(v0v);
  o.beta = 2.0 * mu / o.r0 - v0v.squaredNorm();
  o.zeta0 = mu - o.beta * o.r0;
  if (!std::isfinite(o.beta) || !std::isfinite(o.eta0) || !std::isfinite(dt) || !(o.r0 > 0.0) ||
      !(mu > 0.0))
    throw RunError("Kepler drift: invalid two-body state (r = 0, mu <= 0 or non-finite)");
  if (dt == 0.0) return {0.0, 0.0, 0.0, 0.0};
  // Bound orbit: the state is periodic, so drop whole periods P = 2 pi mu / beta^(3/2) (the test
  // |dt| > P is done squared, without the square root, as most drifts are short).
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (o.beta > 0.0 && dt * dt * o.beta * o.beta * o.beta > kTwoPi * kTwoPi * mu * mu) {
    const double period = kTwoPi * mu / (o.beta * std::sqrt(o.beta));
    dt = std::fmod(dt, period);
  }
  const double h2 = o.beta < 0.0 ? r0v.cross(v0v).squaredNorm() : 0.0;  // hyperbolae only
  const double s = solve_universal(o, dt, h2);
  const GFunctions G = gfunctions(o.beta, s);
  // g has two forms, equal at the root; take the one whose terms are smaller (less cancellation:
  // far along a hyperbola r0 G1 and eta0 G2 are huge and nearly opposite).
  const double g_a = o.r0 * G.G1 + o.eta0 * G.G2, g_b = dt - mu * G.G3;
  const bool use_b =
      std::fabs(dt) + std::fabs(mu * G.G3) < std::fabs(o.r0 * G.G1) + std::fabs(o.eta0 * G.G2);
  const double inv_r0 = 1.0 / o.r0;
  const double fm1 = -mu * G.G2 * inv_r0, g = use_b ? g_b : g_a;
  // r from the new position (accurate once f and g are) rather than from r0 G0 + eta0 G1 + mu G2.
  const double inv_r = 1.0 / (r0v + fm1 * r0v + g * v0v).norm();
  return {fm1, g, -mu * G.G1 * inv_r * inv_r0, -mu * G.G2 * inv_r};
}

}  // namespace

FG kepler_fg(double mu, const Vec3& r0, const Vec3& v0, double dt) {
  FG c = kepler_increments(mu, r0, v0, dt);
  c.f += 1.0;
  c.gdot += 1.0;
  return c;
}

void kepler_drift(double mu, Vec3& r, Vec3& v, double dt) {
  const FG c = kepler_increments(mu, r, v, dt);
  const Vec3 r0 = r, v0 = v;
  r = r0 + (c.f * r0 + c.g * v0);
  v = v0 + (c.fdot * r0 + c.gdot * v0);
}

}  // namespace orbita::nbody
