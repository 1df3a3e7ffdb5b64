// The toy star's breathing period (analysis/toy_star.hpp) in its small-amplitude limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "orbita/analysis/toy_star.hpp"

namespace orbita::analysis {
namespace {

TEST(ToyStar, SmallAmplitudePeriodIsTheLinearOne) {
  // Linearised, omega^2 = 3 nu^2 (Monaghan & Price 2004): P = 2 pi / (sqrt 3 nu), independent of
  // K. The finite-amplitude correction is second order in A0, and shortens the period: measured
  // -2.8e-8 at A0 = 1e-3, -2.8e-6 at 1e-2, -2.5e-3 at 0.3.
  for (double nu : {1.0, 2.0}) {
    const double linear = 2 * std::numbers::pi / (std::sqrt(3.0) * nu);
    EXPECT_NEAR(toy_star_period(1e-3, 0.25, nu) / linear, 1.0, 1e-7);
    EXPECT_NEAR(toy_star_period(1e-3, 1.0, nu) / linear, 1.0, 1e-7);
  }
}

}  // namespace
}  // namespace orbita::analysis
