// Orbital elements <-> Cartesian, anomalies.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "orbita/core/errors.hpp"
#include "orbita/nbody/elements.hpp"

namespace orbita::nbody {
namespace {

constexpr double kPi = std::numbers::pi;

double angle_diff(double a, double b) {
  return std::fabs(std::remainder(a - b, 2.0 * kPi));
}

TEST(Elements, CircularEquatorialOrbitByHand) {
  // a = 2, mu = 1: r = (2, 0, 0), v = (0, sqrt(1/2), 0) exactly.
  const StateVector s = elements_to_cartesian(1.0, Elements{2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR((s.r - Vec3(2, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.v - Vec3(0, std::sqrt(0.5), 0)).norm(), 0.0, 1e-15);
}

TEST(Elements, RoundTripEllipticAndHyperbolic) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    Elements el;
    const bool hyp = i % 2;
    el.e = hyp ? 1.0 + 5.0 * U(rng) + 1e-3 : 0.01 + 0.98 * U(rng);
    el.a = hyp ? -(0.5 + U(rng)) : 0.5 + U(rng);
    el.inc = 0.05 + 3.0 * U(rng);  // away from the degenerate 0 and pi
    el.Omega = 2 * kPi * U(rng);
    el.omega = 2 * kPi * U(rng);
    el.f = hyp ? (2 * U(rng) - 1) * 0.9 * std::acos(-1.0 / el.e) : (2 * U(rng) - 1) * kPi;
    const StateVector s = elements_to_cartesian(1.3, el);
    const Elements b = cartesian_to_elements(1.3, s.r, s.v);
    // Tolerances: the conversion is a few dozen flops, 1e-11 allows the ~1/sin(inc) and 1/e
    // amplification of round-off at the sampled extremes.
    EXPECT_NEAR(b.a, el.a, 1e-12 * std::fabs(el.a));
    EXPECT_NEAR(b.e, el.e, 1e-12);
    EXPECT_NEAR(b.inc, el.inc, 1e-11);
    EXPECT_LT(angle_diff(b.Omega, el.Omega), 1e-11);
    EXPECT_LT(angle_diff(b.omega, el.omega), 1e-10);
    EXPECT_LT(angle_diff(b.f, el.f), 1e-10);
    EXPECT_NEAR(mean_to_true_anomaly(b.M, b.e), b.f, 1e-10);
  }
}

TEST(Elements, KeplerEquationAllConics) {
  for (double e : {0.0, 0.3, 0.9, 0.99999, 1.0, 1.00001, 2.0, 10.0}) {
    for (double M : {-20.0, -1.0, -1e-6, 0.0, 0.4, 3.0, 50.0}) {
      if (e < 1.0 && std::fabs(M) > 10) continue;
      const double f = mean_to_true_anomaly(M, e);
      const double back = true_to_mean_anomaly(f, e);
      const double expect = e < 1.0 ? std::remainder(M, 2 * kPi) : M;
      // f = 2 atan(sqrt((1+e)/(1-e)) tan(E/2)) amplifies round-off by sqrt((1+e)/|1-e|) as
      // e -> 1 (the parabola itself, Barker's closed form, is well conditioned).
      const double cond = e == 1.0 ? 1.0 : std::sqrt((1.0 + e) / std::fabs(1.0 - e));
      EXPECT_NEAR(back, expect, 1e-13 * cond * std::max(1.0, std::fabs(M)))
          << "e " << e << " M " << M;
    }
  }
}

TEST(Elements, DegenerateStatesGiveNaNNotExceptions) {
  const Elements r = cartesian_to_elements(1.0, Vec3(1, 0, 0), Vec3(0.5, 0, 0));  // radial
  EXPECT_EQ(r.e, 1.0);
  EXPECT_TRUE(std::isnan(r.inc));
  EXPECT_TRUE(std::isnan(cartesian_to_elements(1.0, Vec3::Zero(), Vec3(1, 0, 0)).a));
  EXPECT_THROW(elements_to_cartesian(1.0, Elements{-1.0, 0.5, 0, 0, 0, 0, 0}), InputError);
  EXPECT_THROW(elements_to_cartesian(1.0, Elements{1.0, 2.0, 0, 0, 0, 0, 0}), InputError);
}

}  // namespace
}  // namespace orbita::nbody
