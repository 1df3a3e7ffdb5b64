// Linear theory of the shear layer (analysis/shear_layer.hpp) in its known limits.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "orbita/analysis/shear_layer.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::analysis {
namespace {

constexpr double k2 = 4 * std::numbers::pi;  // two wavelengths across the unit box

TEST(ShearLayerTheory, IncompressibleLimitOfTheSheet) {
  // c -> infinity (P = 1e12): omega = k (rho1 v1 + rho2 v2)/(rho1 + rho2) + i k |dv|
  // sqrt(rho1 rho2)/(rho1 + rho2), up to O(k^2 U^2/c^2) ~ 1e-11 relative.
  ShearLayer s;
  s.pressure = 1e12;
  const std::complex<double> w = shear_layer_frequency(s, k2);
  EXPECT_NEAR(w.real(), k2 * (-0.5 + 2 * 0.5) / 3, 1e-8);
  EXPECT_NEAR(w.imag(), k2 * std::sqrt(2.0) / 3, 1e-8);
}

TEST(ShearLayerTheory, CompressibilityAndThicknessLowerTheRate) {
  // The scene's state (P = 2.5, gamma = 5/3: shear Mach 0.49 and 0.69 in the two media)
  // lowers the sheet's rate (Miles 1958); a ramp of width L lowers it further, continuously:
  // at L = 1e-5 (k L = 1.3e-4) the smooth-layer shooting must reproduce the sheet to 1e-3
  // (the rate falls linearly in k L with coefficient ~2 for small k L: measured 0.3 % at
  // L = 1e-4, 25 % at L = 0.01), and it decreases with L.
  ShearLayer s;
  const double incompressible = k2 * std::sqrt(2.0) / 3;
  const double sheet = shear_layer_frequency(s, k2).imag();
  EXPECT_LT(sheet, incompressible);
  EXPECT_GT(sheet, 0.8 * incompressible);
  s.smoothing = 1e-5;
  EXPECT_NEAR(shear_layer_frequency(s, k2).imag() / sheet, 1.0, 1e-3);
  double prev = sheet;
  for (double L : {0.01, 0.025, 0.05}) {
    s.smoothing = L;
    const double rate = shear_layer_frequency(s, k2).imag();
    std::printf("L = %.3f: growth rate %.4f (sheet %.4f, incompressible sheet %.4f)\n", L, rate,
                sheet, incompressible);
    EXPECT_LT(rate, prev);
    prev = rate;
  }
  // Far above the shear Mach number of stabilisation (dv > ~2 sqrt(2) c) the sheet is stable.
  ShearLayer fast{1.0, -4.0, 1.0, 4.0, 0.6, 5.0 / 3.0, 0.0};
  EXPECT_THROW(shear_layer_frequency(fast, k2), RunError);
}

}  // namespace
}  // namespace orbita::analysis
