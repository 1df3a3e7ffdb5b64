// Slices and 3D grids: a uniform lattice has the analytic density, Shepard normalisation is exact
// for a constant field, and the grid agrees with the slice through the same plane.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/maps/column.hpp"
#include "orbita/maps/grid_map.hpp"
#include "orbita/maps/slice.hpp"

namespace orbita::maps {
namespace {

using kernels::KernelKind;

// n^3 particles on a cubic lattice of spacing 1/n filling [-0.5, 0.5)^3 with density rho0 = 1,
// h = eta / n; field a = 3.7 everywhere.
SphSample lattice(int n, double eta) {
  SphSample p;
  p.density = true;
  const double d = 1.0 / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        p.u.push_back(-0.5 + (i + 0.5) * d);
        p.v.push_back(-0.5 + (j + 0.5) * d);
        p.w.push_back(-0.5 + (k + 0.5) * d);
        p.m.push_back(d * d * d);
        p.h.push_back(eta * d);
        p.rho.push_back(1.0);
        p.a.push_back(3.7);
      }
  return p;
}

// Largest |map - value| over pixels at least `margin` inside [-0.5, 0.5]^2.
double interior_error(const Map2D& m, double value, double margin) {
  double worst = 0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double x = m.x0 + (i + 0.5) * m.dx(), y = m.y0 + (j + 0.5) * m.dy();
      if (std::abs(x) > 0.5 - margin || std::abs(y) > 0.5 - margin) continue;
      worst = std::max(worst, std::abs(m.at(i, j) - value));
    }
  return worst;
}

PlaneSpec plane(int n) {
  PlaneSpec s;
  s.nx = s.ny = n;
  s.x0 = s.y0 = -0.6, s.x1 = s.y1 = 0.6;
  s.w0 = 0.013;
  return s;
}

// SPH summation on a lattice reproduces a uniform density only to the kernel's discretisation
// error, which for h = 1.5 dx is below 1e-3 for the M4 and Wendland C4 kernels (and ~1e-2 at
// h = 1.2 dx for M4): the tolerances below are those errors with a factor ~2 margin.
TEST(Slice, UniformLatticeHasTheAnalyticDensity) {
  const SphSample p = lattice(20, 1.5);
  const double margin = 2 * 1.5 / 20 * 2.5 + 0.02;  // beyond the supports of the edge particles
  EXPECT_LT(interior_error(slice_map(p, plane(96), kernels::KernelKind::cubic, false), 1.0, margin),
            2e-3);
  EXPECT_LT(
      interior_error(slice_map(p, plane(96), kernels::KernelKind::wendland_c4, false), 1.0, margin),
      2e-3);
}

TEST(Slice, ShepardMakesAConstantFieldExact) {
  SphSample p = lattice(12, 1.2);
  p.density = false;
  const Map2D plain = slice_map(p, plane(64), kernels::KernelKind::cubic, false);
  const Map2D shep = slice_map(p, plane(64), kernels::KernelKind::cubic, true);
  // Shepard: sum (m/rho) a W / sum (m/rho) W = a to rounding wherever a particle reaches.
  int reached = 0;
  for (std::size_t q = 0; q < shep.v.size(); ++q)
    if (shep.v[q] != 0) {
      ++reached;
      ASSERT_NEAR(shep.v[q], 3.7, 1e-12);
    }
  EXPECT_GT(reached, 1000);
  // Without it, the interior shows the lattice error (a few 1e-3 at h = 1.2 dx, scaled by 3.7)
  // and the edges fall off: the test can tell the two apart.
  EXPECT_LT(interior_error(plain, 3.7, 0.3), 3.7 * 2e-2);
  EXPECT_GT(std::abs(plain.at(2, 32) - 3.7), 0.5);
}

TEST(Column, UniformLatticeProjectsToRhoTimesDepth) {
  const SphSample p = lattice(20, 1.5);
  PlaneSpec s = plane(112);
  s.x0 = s.y0 = -0.7, s.x1 = s.y1 = 0.7;  // supports reach 0.475 + 2 x 0.075 = 0.625
  const Map2D m = column_map(p, s, ProjectedKernel(kernels::KernelKind::cubic));
  // Sigma = rho0 x depth = 1 x 1; the 2D lattice sum of the projected kernel is smoother than the
  // 3D one, so the slice tolerance holds.
  EXPECT_LT(interior_error(m, 1.0, 2 * 1.5 / 20 * 2.5 + 0.02), 2e-3);
  // And the image holds all the mass (every support is inside it).
  EXPECT_NEAR(m.integral(), 1.0, 1e-9);
}

TEST(Grid, MiddleLayerEqualsTheSliceThroughIt) {
  SphSample p = lattice(10, 1.3);
  Grid3D g;
  g.n = {24, 24, 5};
  g.lo = {-0.6, -0.6, 0.013 - 2.5 * 0.05};
  g.hi = {0.6, 0.6, 0.013 + 2.5 * 0.05};  // middle layer centre at w = 0.013
  grid_map(p, g, kernels::KernelKind::quintic, false);
  PlaneSpec s = plane(24);
  const Map2D sl = slice_map(p, s, kernels::KernelKind::quintic, false);
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i)
      ASSERT_NEAR(g.v[g.index(i, j, 2)], sl.at(i, j), 1e-12 * (1 + std::abs(sl.at(i, j))));
  // Mid-lattice cells hold the analytic density to the lattice error (h = 1.3 dx: < 1e-2).
  EXPECT_NEAR(g.v[g.index(12, 12, 2)], 1.0, 1e-2);
}

}  // namespace
}  // namespace orbita::maps
