// Universal-variable Kepler drift against an independent long-double reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>

#include "orbita/analysis/kepler.hpp"
#include "orbita/nbody/elements.hpp"
#include "orbita/nbody/kepler.hpp"
#include "random_orbit.hpp"

namespace orbita::nbody {
namespace {

using analysis::Vec3L;

Vec3L to_l(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
double rel_err(const Vec3& x, const Vec3L& ref) {
  long double d2 = 0, r2 = 0;
  for (int c = 0; c < 3; ++c) {
    d2 += (x[c] - ref[c]) * (x[c] - ref[c]);
    r2 += ref[c] * ref[c];
  }
  return static_cast<double>(std::sqrt(d2 / r2));
}

TEST(Stumpff, IdentitiesAndClosedForms) {
  // c_k(z) = 1/k! - z c_{k+2}(z) on both sides of the series/closed-form switches.
  for (double z : {-50.0, -16.0000001, -15.9999999, -4.0, -1e-3, 0.0, 1e-3, 0.9999999, 3.9999999,
                   4.0000001, 30.0}) {
    const Stumpff c = stumpff(z);
    EXPECT_NEAR(c.c0, 1.0 - z * c.c2, 1e-15 * std::max(1.0, std::fabs(z * c.c2))) << z;
    EXPECT_NEAR(c.c1, 1.0 - z * c.c3, 1e-15 * std::max(1.0, std::fabs(z * c.c3))) << z;
  }
  const Stumpff p = stumpff(4.0), m = stumpff(-4.0);
  EXPECT_NEAR(p.c2, (1.0 - std::cos(2.0)) / 4.0, 1e-16);
  EXPECT_NEAR(p.c3, (2.0 - std::sin(2.0)) / 8.0, 1e-16);
  EXPECT_NEAR(m.c3, (std::sinh(2.0) - 2.0) / 8.0, 1e-16);
  // Series side of the switches (z = 4, z = -16) against the closed forms there: no jump. The
  // closed forms themselves are good to a few ulp at these x (1 - sin x / x = 0.55 at x = 2).
  const double x = std::sqrt(3.9999999), y = std::sqrt(15.9999999);
  EXPECT_NEAR(stumpff(3.9999999).c3, (x - std::sin(x)) / (x * x * x), 4e-16);
  EXPECT_NEAR(stumpff(-15.9999999).c3, (std::sinh(y) - y) / (y * y * y), 4e-16);
  EXPECT_NEAR(stumpff(-15.9999999).c2, (std::cosh(y) - 1.0) / (y * y), 4e-16);
}

// A random orbit about mu = 1 and a drift of 1e-6 .. 1e3 periods (sign random).
struct Case {
  Vec3 r, v;
  double dt;
};

Case random_case(std::mt19937_64& rng, bool hyperbolic) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const test::RandomOrbit o = test::random_orbit(rng, hyperbolic);
  const double dt = o.period * std::pow(10.0, -6.0 + 9.0 * U(rng)) * (U(rng) < 0.5 ? -1.0 : 1.0);
  return {o.s.r, o.s.v, dt};
}

// Intrinsic sensitivity of a drift: the spread of the reference when the double inputs (r0, v0
// and dt) are moved by one unit in the last place. No double-precision algorithm can do better than
// this (a drift over 1e3 periods of an e = 0.9999 orbit amplifies input round-off by ~1e4 and
// more), so the tolerance is max(stated, 8 x this floor).
double conditioning_floor(const Vec3& r0, const Vec3& v0, double dt0, const analysis::StateL& ref) {
  double spread = 0.0;
  for (int k = 0; k < 7; ++k) {
    Vec3 r = r0, v = v0;
    double dt = dt0;
    double& q = k < 3 ? r[k] : (k < 6 ? v[k - 3] : dt);
    q = std::nextafter(q, k % 2 ? 1e300 : -1e300);
    const analysis::StateL p = analysis::kepler_propagate(1.0L, to_l(r), to_l(v), dt);
    const Vec3 pr(static_cast<double>(p.r[0]), static_cast<double>(p.r[1]),
                  static_cast<double>(p.r[2]));
    const Vec3 pv(static_cast<double>(p.v[0]), static_cast<double>(p.v[1]),
                  static_cast<double>(p.v[2]));
    spread = std::max({spread, rel_err(pr, ref.r), rel_err(pv, ref.v)});
  }
  return spread;
}
double conditioning_floor(const Case& c, const analysis::StateL& ref) {
  return conditioning_floor(c.r, c.v, c.dt, ref);
}

// The solver evaluates beta = 2 mu / r0 - v0^2, the period and the reduced time with about ten
// roundings, so its error is a few times the one-ulp input floor (measured worst: 6.6x in 1e5
// cases).
double floor_factor() {
  if (const char* s = std::getenv("ORBITA_KEPLER_FLOOR")) return std::atof(s);
  return 8.0;
}

long cases_from_env(long fallback) {
  if (const char* s = std::getenv("ORBITA_KEPLER_CASES")) return std::atol(s);
  return fallback;
}

// The full check is 1e6 cases: this test runs 1e5 (about 1 s) and ctest also runs it with
// ORBITA_KEPLER_CASES=1000000 as KeplerDrift.MillionRandomCases (tests/CMakeLists.txt).
TEST(KeplerDrift, RandomCasesAgainstLongDoubleReference) {
  const long n = cases_from_env(100000);
  const double kFloorFactor = floor_factor();
  // A round trip is held to its own floor: the exact backward drift of the rounded forward
  // state misses the start by rel_err(start, back) (the forward error carried back), and the
  // backward leg adds its solver error, measured against ITS one-ulp sensitivity: a leg that ends
  // near the pericentre of an e -> 1 orbit is far more sensitive than the forward leg that left it
  // (worst of the 1e6 cases: forward floor 1.3e-13, backward 1.1e-11, trip 4.3e-11 = 3.7x its own
  // floor but 98x twice the forward floor, so that proxy would be far too tight). The factor is
  // twice the one-leg factor: the backward legs' worst is 9.2x their floor (case 15245: it ends at
  // the pericentre of an e = 0.99915 orbit, where r = r0 + (f - 1) r0 + g v0 cancels 150-fold).
  const double kTripFactor = 2.0 * kFloorFactor;
  std::mt19937_64 rng(20261212);
  double worst_ratio = 0.0, worst_plain = 0.0, worst_trip = 0.0;
  long limited = 0;
  double worst_over_floor = 0.0, worst_trip_over_floor = 0.0;
  for (long i = 0; i < n; ++i) {
    const Case c = random_case(rng, i % 4 == 3);
    Vec3 r = c.r, v = c.v;
    kepler_drift(1.0, r, v, c.dt);
    const analysis::StateL ref = analysis::kepler_propagate(1.0L, to_l(c.r), to_l(c.v), c.dt);
    const double err = std::max(rel_err(r, ref.r), rel_err(v, ref.v));
    double tol = 1e-13;  // the acceptance tolerance on the relative position error
    double floor = 0.0;
    if (err > tol) {
      floor = conditioning_floor(c, ref);
      tol = std::max(tol, kFloorFactor * floor);
      ++limited;
    }
    worst_plain = std::max(worst_plain, err);
    if (floor > 0.0 && err / floor > worst_over_floor) {
      worst_over_floor = err / floor;
      if (std::getenv("ORBITA_KEPLER_VERBOSE")) {
        const Elements el = cartesian_to_elements(1.0, c.r, c.v);
        std::printf("case %ld: a %.3g e %.8f f %.3f dt/P %.3g err %.2e floor %.2e\n", i, el.a, el.e,
                    el.f, c.dt / (2 * std::numbers::pi * std::pow(std::fabs(el.a), 1.5)), err,
                    floor);
      }
    }
    worst_ratio = std::max(worst_ratio, err / tol);
    ASSERT_LE(err, tol) << "case " << i << " dt " << c.dt << " floor " << floor;
    // Forward then backward: the 1e-14 round-trip bound. The forward result is rounded to
    // double; the exact backward drift of that rounded state (long-double reference) misses the
    // start by a floor (large for long hyperbolic legs); each leg adds its input sensitivity.
    const Vec3 rf = r, vf = v;
    kepler_drift(1.0, r, v, -c.dt);
    const double trip = (r - c.r).norm() / c.r.norm();
    double trip_tol = 1e-14;
    if (trip > trip_tol) {
      const analysis::StateL back = analysis::kepler_propagate(1.0L, to_l(rf), to_l(vf), -c.dt);
      const double trip_floor = rel_err(c.r, back.r) + conditioning_floor(rf, vf, -c.dt, back);
      trip_tol = std::max(trip_tol, kTripFactor * trip_floor);
      worst_trip_over_floor = std::max(worst_trip_over_floor, trip / trip_floor);
    }
    worst_trip = std::max(worst_trip, trip / trip_tol);
    ASSERT_LE(trip, trip_tol) << "round trip, case " << i << " dt " << c.dt << " e "
                              << cartesian_to_elements(1.0, c.r, c.v).e << " a "
                              << cartesian_to_elements(1.0, c.r, c.v).a << " f "
                              << cartesian_to_elements(1.0, c.r, c.v).f;
  }
  RecordProperty("worst_relative_error", std::to_string(worst_plain));
  std::printf(
      "kepler: %ld cases, worst error %.2e, %ld above 1e-13 (allowed: %.0fx their conditioning "
      "floor, round trips %.0fx); worst error/tolerance %.2f, round trip %.2f; worst error/floor "
      "%.2f, trip/floor %.2f\n",
      n, worst_plain, limited, kFloorFactor, kTripFactor, worst_ratio, worst_trip, worst_over_floor,
      worst_trip_over_floor);
}

TEST(KeplerDrift, ParabolaMatchesBarker) {
  // Parabola with q = 1, mu = 1: D + D^3/3 = sqrt(mu / (2 q^3)) t (Barker), r = q (1 + D^2).
  const double q = 1.0;
  Vec3 r(q, 0.0, 0.0), v(0.0, std::sqrt(2.0 / q), 0.0);
  for (double t : {1e-3, 0.7, 10.0, 1e4, -5.0}) {
    Vec3 rr = r, vv = v;
    kepler_drift(1.0, rr, vv, t);
    const double M = std::sqrt(1.0 / (2.0 * q * q * q)) * t;
    const double w = std::cbrt(1.5 * M + std::sqrt(1.0 + 2.25 * M * M));
    const double D = w - 1.0 / w;
    const Vec3 expect(q * (1.0 - D * D), 2.0 * q * D, 0.0);
    EXPECT_LE((rr - expect).norm() / expect.norm(), 1e-13) << t;        // Barker is closed form
    EXPECT_NEAR(0.5 * vv.squaredNorm() - 1.0 / rr.norm(), 0.0, 1e-13);  // zero energy
  }
}

TEST(KeplerDrift, ZeroStepIsIdentityAndBadInputThrows) {
  Vec3 r(1, 0, 0), v(0, 1, 0);
  kepler_drift(1.0, r, v, 0.0);
  EXPECT_EQ(r, Vec3(1, 0, 0));
  Vec3 z = Vec3::Zero();
  EXPECT_THROW(kepler_drift(1.0, z, v, 1.0), RunError);
  Vec3 nanv(std::nan(""), 0, 0);
  EXPECT_THROW(kepler_drift(1.0, r, nanv, 1.0), RunError);
}

}  // namespace
}  // namespace orbita::nbody
