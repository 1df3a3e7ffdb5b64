// Potential of a uniform sphere, phi(r) = -G M (3 R^2 - r^2) / (2 R^3) inside, against the tree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

double analytic(double r, double M, double R) {
  return -M * (3 * R * R - r * r) / (2 * R * R * R);
}

TEST(UniformSphere, LatticePotentialWithinOnePercent) {
  // ~10^4 particles on a cubic lattice (no Poisson noise). The lattice sphere's radius is fixed
  // by its volume, (4 pi / 3) R^3 = N dx^3. Expected deviations: kernel smoothing adds
  // (2 pi / 3) G rho <r^2>_W ~ 0.3 % of |phi| in the interior and smears the surface over ~2h,
  // the ragged lattice surface adds ~dx/R ~ 0.5 % near the edge; the tree error is 1e-4.
  // So 1 % over every particle is the physical tolerance.
  const double M = 1.0, dx = 0.075;
  test::Gas g = test::lattice_sphere(dx, M, 1.0);
  const double R = std::cbrt(3.0 * static_cast<double>(g.size()) / (4 * std::numbers::pi)) * dx;
  std::vector<double> ax, ay, az, phi;
  tree_accelerations(g.view(), TreeOptions{}, ax, ay, az, &phi);
  double worst = 0, worst_inner = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r = std::sqrt(g.x[i] * g.x[i] + g.y[i] * g.y[i] + g.z[i] * g.z[i]);
    const double e = std::abs(phi[i] / analytic(std::min(r, R), M, R) - 1);
    worst = std::max(worst, e);
    if (r < 0.8 * R) worst_inner = std::max(worst_inner, e);
  }
  std::printf("N = %zu, R_eff = %.4f: worst |dphi/phi| %.2e (r < 0.8R: %.2e)\n", g.size(), R, worst,
              worst_inner);
  EXPECT_LT(worst, 1e-2);
  EXPECT_LT(worst_inner, 5e-3);
}

TEST(UniformSphere, RandomPositionsPotentialWithinOnePercentOnAverage) {
  // 10^4 random positions: the potential at a particle fluctuates by ~ G m sqrt(N <1/d^2>) ~ 1 %
  // of |phi| (Poisson noise of the sample, not of the solver), so the per-particle bound is 4 %
  // and the 1 % requirement is applied to the median and to shell means (noise / sqrt(N_shell)).
  const double M = 1.0, R = 1.0;
  const test::Gas g = test::uniform_sphere(10000, M, R, 5);
  std::vector<double> ax, ay, az, phi;
  tree_accelerations(g.view(), TreeOptions{}, ax, ay, az, &phi);
  std::vector<double> err;
  constexpr int kShells = 5;  // shells in r/R up to 0.9 (the outer 10 % is smeared by h ~ 0.09)
  double shell_sum[kShells] = {}, shell_ref[kShells] = {};
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r = std::sqrt(g.x[i] * g.x[i] + g.y[i] * g.y[i] + g.z[i] * g.z[i]);
    const double ref = analytic(r, M, R);
    err.push_back(std::abs(phi[i] / ref - 1));
    const int s = static_cast<int>(r / (0.9 * R) * kShells);
    if (s < kShells) shell_sum[s] += phi[i], shell_ref[s] += ref;
  }
  const double median = test::quantile(err, 0.5), worst = test::quantile(err, 1.0);
  std::printf("random sphere: median |dphi/phi| %.2e, max %.2e\n", median, worst);
  EXPECT_LT(median, 1e-2);
  EXPECT_LT(worst, 4e-2);
  for (int s = 0; s < kShells; ++s) EXPECT_NEAR(shell_sum[s] / shell_ref[s], 1.0, 1e-2) << s;
}

}  // namespace
}  // namespace orbita::gravity
