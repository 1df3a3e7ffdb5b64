// Eddington's inversion against the closed-form distribution functions of Hernquist (1990,
// eq. 17) and Plummer (Binney & Tremaine 2008, eq. 4.83).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "orbita/galaxy/eddington.hpp"
#include "orbita/galaxy/profiles.hpp"

namespace orbita::galaxy {
namespace {

double worst_error(const gravity::MassModel& model, double (*exact)(double, double, double),
                   double M, double a) {
  const EddingtonDf df(self_consistent_system(model), EddingtonGrid{1e-4 * a, 1e4 * a});
  EXPECT_EQ(df.negative_values(), 0);
  const double psi0 = df.psi(0.0);
  double worst = 0;
  for (double x : {0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95}) {
    const double eps = x * psi0, e = df.f(eps) / exact(eps, M, a) - 1;
    std::printf("  eps/Psi0 = %.2f: f/f_exact - 1 = %+.2e\n", x, e);
    worst = std::max(worst, std::abs(e));
  }
  return worst;
}

TEST(Eddington, HernquistMatchesClosedFormWithinOnePercent) {
  // Tolerance 1 % (the brief); the table's own error is ~1e-5 (linear d2rho/dPsi2 on 4000
  // log-spaced radii, log-log interpolation of f on 1000 energies) over 0.01 < eps/Psi0 < 0.95.
  const double M = 2.0, a = 0.5;
  EXPECT_LT(worst_error(gravity::HernquistModel{M, a}, hernquist_df, M, a), 1e-2);
}

TEST(Eddington, PlummerMatchesClosedFormWithinOnePercent) {
  const double M = 1.0, a = 1.0;
  EXPECT_LT(worst_error(gravity::PlummerModel{M, a}, plummer_df, M, a), 1e-2);
}

TEST(Eddington, PotentialIntegratedFromTheMassMatchesTheModel) {
  // Without a potential function Psi comes from int M/r^2 (Simpson on the table): Hernquist's
  // M/(r + a) to 1e-5 (its tail beyond r_max = 1e4 a is Keplerian to 1e-4 of a tiny Psi).
  SphericalSystem s = self_consistent_system(gravity::HernquistModel{1.0, 1.0});
  s.potential = nullptr;
  const EddingtonDf df(s, EddingtonGrid{});
  for (double r : {1e-3, 0.1, 1.0, 10.0, 100.0})
    EXPECT_NEAR(df.psi(r) * (r + 1.0), 1.0, 1e-5) << "r = " << r;
}

}  // namespace
}  // namespace orbita::galaxy
