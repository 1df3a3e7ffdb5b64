// The vectorised Kepler drift (the Wisdom-Holman drift of all bodies) against the long-double
// reference and against the scalar solver, on the drifts it takes itself (short, bound) and on
// the hard cases it must hand to the scalar solver.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "kepler/kepler_batch.hpp"
#include "orbita/analysis/kepler.hpp"
#include "orbita/nbody/elements.hpp"
#include "orbita/nbody/kepler.hpp"
#include "random_orbit.hpp"

namespace orbita::nbody {
namespace {

double rel_err(const Vec3& x, const analysis::Vec3L& ref) {
  long double d2 = 0, r2 = 0;
  for (int c = 0; c < 3; ++c) {
    d2 += (x[c] - ref[c]) * (x[c] - ref[c]);
    r2 += ref[c] * ref[c];
  }
  return static_cast<double>(std::sqrt(d2 / r2));
}

struct Batch {
  std::vector<double> mu;
  std::vector<Vec3> r, v;
};

// n bodies with random elements about random mu; every third one hard (e up to 0.9999 at any
// phase, or hyperbolic) so that both paths run inside one chunk.
Batch random_batch(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Batch b;
  for (std::size_t i = 0; i < n; ++i) {
    Elements el;
    const bool hard = i % 3 == 2;
    const bool hyperbolic = hard && U(rng) < 0.5;
    el.a = (hyperbolic ? -1.0 : 1.0) * std::pow(10.0, 2.0 * U(rng) - 1.0);
    el.e = hyperbolic ? 1.0 + 3.0 * U(rng) : (hard ? 0.9999 * U(rng) : 0.3 * U(rng));
    el.inc = std::numbers::pi * U(rng);
    el.Omega = 2 * std::numbers::pi * U(rng);
    el.omega = 2 * std::numbers::pi * U(rng);
    el.f = hyperbolic ? (2 * U(rng) - 1) * 0.8 * std::acos(-1.0 / el.e)
                      : 2 * std::numbers::pi * U(rng);
    const double mu = 0.5 + U(rng);
    const StateVector s = elements_to_cartesian(mu, el);
    b.mu.push_back(mu);
    b.r.push_back(s.r);
    b.v.push_back(s.v);
  }
  return b;
}

TEST(KeplerBatch, AgreesWithScalarSolverOnEveryPath) {
  // Batch and scalar implement the same equations; on vectorised lanes they can differ through
  // the first guess, the number of Stumpff series terms (the batch takes at least as many) and
  // the last iterate, i.e. a few ulp amplified by the drift's conditioning, which for these
  // moderately conditioned orbits stays below 4e-15 relative (the scalar solver's own error is
  // ~1e-15; near e = 1 see HardCases below). Lanes handed to the scalar solver are bit-identical.
  std::mt19937_64 rng(7);
  std::size_t fast = 0, scalar = 0;
  for (double dt : {1e-4, 0.03, -0.2, 0.5, 2.0, -20.0}) {
    for (std::size_t n : {1u, 7u, 8u, 29u}) {
      Batch b = random_batch(rng, n);
      Batch s = b;
      const detail::BatchCounts c =
          detail::kepler_drift_batch(n, b.mu.data(), b.r.data(), b.v.data(), dt);
      ASSERT_EQ(c.failed, 0u);
      fast += n - c.scalar;
      scalar += c.scalar;
      for (std::size_t i = 0; i < n; ++i) {
        kepler_drift(s.mu[i], s.r[i], s.v[i], dt);
        EXPECT_LE((b.r[i] - s.r[i]).norm() / s.r[i].norm(), 4e-15) << "dt " << dt << " " << i;
        EXPECT_LE((b.v[i] - s.v[i]).norm() / s.v[i].norm(), 4e-15) << "dt " << dt << " " << i;
      }
    }
  }
  EXPECT_GT(fast, 0u);  // both paths did run
  EXPECT_GT(scalar, 0u);
}

// One-ulp input sensitivity of a drift (as in test_kepler.cpp).
double one_ulp_floor(const Vec3& r0, const Vec3& v0, double dt0, const analysis::StateL& ref) {
  double spread = 0.0;
  for (int k = 0; k < 7; ++k) {
    Vec3 r = r0, v = v0;
    double dt = dt0;
    double& q = k < 3 ? r[k] : (k < 6 ? v[k - 3] : dt);
    q = std::nextafter(q, k % 2 ? 1e300 : -1e300);
    const analysis::StateL p =
        analysis::kepler_propagate(1.0L, {r.x(), r.y(), r.z()}, {v.x(), v.y(), v.z()}, dt);
    const Vec3 pr(static_cast<double>(p.r[0]), static_cast<double>(p.r[1]),
                  static_cast<double>(p.r[2]));
    const Vec3 pv(static_cast<double>(p.v[0]), static_cast<double>(p.v[1]),
                  static_cast<double>(p.v[2]));
    spread = std::max({spread, rel_err(pr, ref.r), rel_err(pv, ref.v)});
  }
  return spread;
}

TEST(KeplerBatch, HardCasesMeetTheScalarSolversTolerance) {
  // The scalar solver's guarantee (test_kepler.cpp): relative error <= 1e-13, or <= 8x the
  // one-ulp conditioning floor where that is larger. The vectorised lanes keep it: wherever they
  // differ from the scalar result by more than 4e-15 (ill-conditioned lanes near e = 1, where a
  // different first guess ends on a different last iterate), they are checked against the
  // long-double reference with that tolerance. 20000 chunks of 8 drawn from the scalar test's
  // distribution (test::random_orbit; 54 % vectorised here). Measured over 1.6e6 lanes of the
  // same distribution (a different draw order): 53 % vectorised, worst batch-scalar difference
  // 9.8e-14, no lane beyond the tolerance.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::size_t fast = 0, checked = 0;
  for (int chunk = 0; chunk < 20000; ++chunk) {
    std::vector<double> mu(8, 1.0), periods(8);
    std::vector<Vec3> r(8), v(8), r0(8), v0(8);
    for (int l = 0; l < 8; ++l) {
      const test::RandomOrbit o = test::random_orbit(rng, l % 4 == 3);
      r0[l] = r[l] = o.s.r;
      v0[l] = o.s.v;
      periods[l] = o.period;
    }
    v = v0;
    const double dt = periods[0] * std::pow(10.0, -6.0 + 6.0 * U(rng)) * (U(rng) < 0.5 ? -1 : 1);
    const detail::BatchCounts c = detail::kepler_drift_batch(8, mu.data(), r.data(), v.data(), dt);
    ASSERT_EQ(c.failed, 0u);
    fast += 8 - c.scalar;
    for (int l = 0; l < 8; ++l) {
      Vec3 rs = r0[l], vs = v0[l];
      kepler_drift(1.0, rs, vs, dt);
      const double d = std::max((r[l] - rs).norm() / rs.norm(), (v[l] - vs).norm() / vs.norm());
      if (d <= 4e-15) continue;
      ++checked;
      const analysis::StateL ref = analysis::kepler_propagate(
          1.0L, {r0[l].x(), r0[l].y(), r0[l].z()}, {v0[l].x(), v0[l].y(), v0[l].z()}, dt);
      const double err = std::max(rel_err(r[l], ref.r), rel_err(v[l], ref.v));
      const double tol = std::max(1e-13, 8.0 * one_ulp_floor(r0[l], v0[l], dt, ref));
      ASSERT_LE(err, tol) << "chunk " << chunk << " lane " << l << " dt " << dt;
    }
  }
  std::printf(
      "batch Kepler, 160000 hard lanes: %zu vectorised, %zu checked against the reference\n", fast,
      checked);
  EXPECT_GT(fast, 40000u);
}

TEST(KeplerBatch, ShortDriftsAgainstLongDoubleReference) {
  // The drifts the vectorised path exists for (Wisdom-Holman steps of P/20 .. P/1e4 of bound
  // orbits, e <= 0.3): 1e-13 relative, the scalar solver's tolerance (these cases are well
  // conditioned: the one-ulp floor of the scalar test is ~1e-16 here).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0;
  for (int rep = 0; rep < 2000; ++rep) {
    std::vector<double> mu(8);
    std::vector<Vec3> r(8), v(8), r0(8), v0(8);
    const double dt = std::pow(10.0, -4.0 + 2.7 * U(rng)) * (U(rng) < 0.5 ? -1 : 1);
    for (int l = 0; l < 8; ++l) {
      Elements el;
      el.a = 0.5 + 2.0 * U(rng);
      el.e = 0.3 * U(rng);
      el.inc = U(rng);
      el.Omega = 6 * U(rng);
      el.omega = 6 * U(rng);
      el.f = 6 * U(rng);
      mu[l] = 1.0 + 0.01 * U(rng);
      const StateVector s = elements_to_cartesian(mu[l], el);
      r[l] = r0[l] = s.r;
      v[l] = v0[l] = s.v;
    }
    // dt in units of the innermost period scale (a = 0.5: P = 2.2): up to P/5.
    ASSERT_EQ(detail::kepler_drift_batch(8, mu.data(), r.data(), v.data(), dt).failed, 0u);
    for (int l = 0; l < 8; ++l) {
      const analysis::StateL ref = analysis::kepler_propagate(
          mu[l], {r0[l].x(), r0[l].y(), r0[l].z()}, {v0[l].x(), v0[l].y(), v0[l].z()}, dt);
      worst = std::max({worst, rel_err(r[l], ref.r), rel_err(v[l], ref.v)});
    }
  }
  std::printf("batch Kepler, 16000 short drifts: worst relative error %.2e\n", worst);
  EXPECT_LE(worst, 1e-13);
}

TEST(KeplerBatch, InvalidOrbitsAreCountedNotThrown) {
  std::vector<double> mu = {1.0, 1.0, 1.0};
  std::vector<Vec3> r = {Vec3(1, 0, 0), Vec3::Zero(), Vec3(std::nan(""), 0, 0)};
  std::vector<Vec3> v = {Vec3(0, 1, 0), Vec3(0, 1, 0), Vec3(0, 1, 0)};
  EXPECT_EQ(detail::kepler_drift_batch(3, mu.data(), r.data(), v.data(), 0.1).failed, 2u);
  Vec3 rr(1, 0, 0), vv(0, 1, 0);
  kepler_drift(1.0, rr, vv, 0.1);
  EXPECT_LE((r[0] - rr).norm(), 4e-15);  // the valid body still moved (tolerance as above)
  EXPECT_EQ(r[1], Vec3::Zero());         // the invalid ones are untouched
}

}  // namespace
}  // namespace orbita::nbody
