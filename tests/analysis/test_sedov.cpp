// The Sedov-Taylor similarity solution (analysis/sedov.hpp) against published constants and its
// own conservation law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "orbita/analysis/sedov.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::analysis {
namespace {

TEST(SedovTaylor, ShockConstantMatchesPublishedValues) {
  // Kamm & Timmes (2007) tabulate xi0 = 1.15167 for gamma = 5/3 in 3D; for gamma = 1.4 their
  // alpha = 0.851 (Taylor 1950: 0.856 for air) gives xi0 = alpha^(-1/5) = 1.0328.
  EXPECT_NEAR(SedovTaylor(5.0 / 3.0, 3).xi0(), 1.15167, 1e-5);
  EXPECT_NEAR(SedovTaylor(1.4, 3).xi0(), 1.0328, 1e-4);
}

TEST(SedovTaylor, StrongShockJumpAndProfileCarryTheEnergy) {
  // Behind the shock the Rankine-Hugoniot strong-shock state; the energy in the sampled
  // profile, summed by an independent midpoint rule over r (2e5 cells), is the E released, in
  // every geometry. The integrand falls to zero at the centre and is smooth up to the shock, so
  // the rule is accurate to ~1e-8; the profile's own RK4 grid gives ~1e-6.
  for (int dim = 1; dim <= 3; ++dim) {
    const double gamma = 5.0 / 3.0, E = 2.0, rho0 = 0.5, t = 0.3;
    const SedovTaylor s(gamma, dim, E, rho0);
    const double R = s.shock_radius(t), U = 2.0 * R / ((dim + 2.0) * t);
    const Primitive in = s.sample(R * (1 - 1e-12), t), out = s.sample(R * (1 + 1e-12), t);
    EXPECT_NEAR(in.rho, rho0 * (gamma + 1) / (gamma - 1), 1e-6);
    EXPECT_NEAR(in.u, 2 * U / (gamma + 1), 1e-6 * U);
    EXPECT_NEAR(in.P, 2 * rho0 * U * U / (gamma + 1), 1e-6 * rho0 * U * U);
    EXPECT_EQ(out.rho, rho0);
    EXPECT_EQ(out.P, 0.0);
    const double shell = dim == 1 ? 2.0 : dim == 2 ? 2 * std::numbers::pi : 4 * std::numbers::pi;
    const int n = 200000;
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      const double r = (k + 0.5) * R / n;
      const Primitive p = s.sample(r, t);
      sum += (0.5 * p.rho * p.u * p.u + p.P / (gamma - 1)) * shell * std::pow(r, dim - 1) * R / n;
    }
    EXPECT_NEAR(sum / E, 1.0, 1e-5) << "dim " << dim;
  }
}

TEST(SedovTaylor, RejectsUnphysicalParameters) {
  EXPECT_THROW(SedovTaylor(1.0, 3), InputError);
  EXPECT_THROW(SedovTaylor(1.4, 4), InputError);
  EXPECT_THROW(SedovTaylor(1.4, 3, -1.0), InputError);
  EXPECT_THROW(SedovTaylor(1.4, 3).sample(0.1, 0.0), InputError);
}

}  // namespace
}  // namespace orbita::analysis
