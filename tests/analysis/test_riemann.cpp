// The exact Riemann solver (analysis/riemann.hpp) against Toro's tabulated star states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "orbita/analysis/riemann.hpp"

namespace orbita::analysis {
namespace {

TEST(ExactRiemann, ReproducesToroSodStarState) {
  // Toro (2009) table 4.2, test 1 (Sod): p* = 0.30313, u* = 0.92745.
  const ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  EXPECT_NEAR(ex.p_star(), 0.30313, 1e-5);
  EXPECT_NEAR(ex.u_star(), 0.92745, 1e-5);
}

TEST(ExactRiemann, ReproducesToroTableFourTwo) {
  // Toro (2009) table 4.2, tests 2-5 (gamma = 1.4): the 123 problem (two rarefactions), the
  // left and right halves of Woodward & Colella's blast wave, and the collision of their shocks.
  struct Case {
    Primitive L, R;
    double p_star, u_star;
  };
  const Case cases[] = {
      {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.0},
      {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975},
      {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633},
      {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 8.68975},
  };
  for (const Case& c : cases) {
    const ExactRiemann ex(c.L, c.R, 1.4);
    // The table's figures carry six significant digits (five for the 123 problem's p*).
    EXPECT_NEAR(ex.p_star(), c.p_star, std::max(5e-6 * c.p_star, 5e-6));
    EXPECT_NEAR(ex.u_star(), c.u_star, std::max(5e-6 * std::abs(c.u_star), 5e-6));
  }
}

}  // namespace
}  // namespace orbita::analysis
