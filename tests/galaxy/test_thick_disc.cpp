// The midplane rotation curve of a thick (sech^2) exponential disc against Freeman's thin disc.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "orbita/galaxy/disc_model.hpp"
#include "orbita/galaxy/thick_disc.hpp"

namespace orbita::galaxy {
namespace {

TEST(ThickDisc, VerticalTransformLimits) {
  // Z(0) = 1; Z(b) = 1 - b ln 2 + O(b^2) (int u sech^2 u du = ln 2); Z ~ 1/b for large b. The
  // Simpson sum is good to ~1e-8 here.
  EXPECT_NEAR(sech2_transform(0.0), 1.0, 1e-8);
  EXPECT_NEAR((1 - sech2_transform(1e-4)) / 1e-4, std::numbers::ln2, 1e-3);
  EXPECT_NEAR(sech2_transform(1e4) * 1e4, 1.0, 1e-3);
}

TEST(ThickDisc, AsymptoticBesselJ1) {
  // The Hankel expansion used beyond x = 20 against std::cyl_bessel_j: 1e-9 absolute.
  for (double x : {20.0, 25.0, 40.0, 100.0, 1000.0, 12345.6})
    EXPECT_NEAR(bessel_j1(x), std::cyl_bessel_j(1.0, x), 1e-9) << "x = " << x;
}

TEST(ThickDisc, ThinLimitIsFreemanAndThicknessLowersTheInnerCurve) {
  // z0 -> 0: the Hankel integral reproduces Freeman's I0 K0 - I1 K1 curve to 1e-4 (quadrature
  // and Z table). z0 = 0.1 Rd: a few per cent lower at Rd, converging to the thin curve
  // outside (the difference falls like (z0/R)^2 at large R).
  const double Rd = 3.0;
  const ThickDiscCurve thin(Rd, 1e-6 * Rd), thick(Rd, 0.1 * Rd);
  for (double q : {0.1, 0.5, 1.0, 2.0, 4.0, 8.0}) {
    const double R = q * Rd, f = exponential_disc_vc2(5.0, Rd, R);
    EXPECT_NEAR(thin.vc2(5.0, R) / f, 1.0, 1e-4) << "R/Rd = " << q;
    std::printf("  R/Rd = %.1f: thick/thin v_c^2 = %.4f\n", q, thick.vc2(5.0, R) / f);
  }
  EXPECT_LT(thick.vc2(5.0, Rd), 0.97 * exponential_disc_vc2(5.0, Rd, Rd));
  EXPECT_NEAR(thick.vc2(5.0, 8 * Rd) / exponential_disc_vc2(5.0, Rd, 8 * Rd), 1.0, 0.01);
}

}  // namespace
}  // namespace orbita::galaxy
