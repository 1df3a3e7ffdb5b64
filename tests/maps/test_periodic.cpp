// Periodic images: maps of a uniform periodic lattice stay uniform up to the box faces.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/maps/column.hpp"
#include "orbita/maps/periodic.hpp"
#include "orbita/maps/slice.hpp"

namespace orbita::maps {
namespace {

using kernels::KernelKind;

// n^3 particles on a cubic lattice filling the periodic box [-0.5, 0.5)^3, rho0 = 1, h = 1.5 / n.
SphSample lattice(int n) {
  SphSample p;
  const double d = 1.0 / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        p.u.push_back(-0.5 + (i + 0.5) * d);
        p.v.push_back(-0.5 + (j + 0.5) * d);
        p.w.push_back(-0.5 + (k + 0.5) * d);
        p.m.push_back(d * d * d);
        p.h.push_back(1.5 * d);
        p.rho.push_back(1.0);
      }
  return p;
}

PeriodicBox unit_box() {
  PeriodicBox b;
  b.lo = {-0.5, -0.5, -0.5}, b.hi = {0.5, 0.5, 0.5}, b.periodic = {true, true, true};
  return b;
}

// The image is exactly the box face, so edge pixels touch the periodic faces.
PlaneSpec box_plane(int n, double w0) {
  PlaneSpec s;
  s.nx = s.ny = n;
  s.x0 = s.y0 = -0.5, s.x1 = s.y1 = 0.5;
  s.w0 = w0;
  return s;
}

double max_deviation(const Map2D& m, double value) {
  double worst = 0;
  for (double x : m.v) worst = std::max(worst, std::abs(x - value));
  return worst;
}

// A slice through the lattice, and (w0 = 0.49) one within a kernel radius of the w faces.
// Tolerance 2e-3: the SPH summation error of the cubic kernel at h = 1.5 dx (test_slice.cpp),
// which images cannot remove; without images the faces lose half the kernel (deviation ~0.5).
TEST(Periodic, SliceOfAPeriodicLatticeIsUniformUpToTheFaces) {
  for (double w0 : {0.013, 0.49}) {
    SphSample p = lattice(16);
    const Map2D open = slice_map(p, box_plane(64, w0), kernels::KernelKind::cubic, false);
    EXPECT_GT(max_deviation(open, 1.0), 0.3) << "negative control, w0 = " << w0;
    const std::size_t n0 = p.u.size();
    const std::size_t added = add_periodic_images(p, unit_box(), 2.0, true);
    EXPECT_EQ(p.u.size(), n0 + added);
    EXPECT_EQ(p.rho.size(), p.u.size());
    const Map2D map = slice_map(p, box_plane(64, w0), kernels::KernelKind::cubic, false);
    EXPECT_LT(max_deviation(map, 1.0), 2e-3) << "w0 = " << w0;
  }
}

// Column density through the box: Sigma = rho0 L = 1 on every pixel. Images only in the plane
// (a column integrates the whole kernel along w already; images along w would count it twice,
// the second check). Tolerance 2e-3 as for the slice (the projected lattice sum is smoother).
TEST(Periodic, ColumnOfAPeriodicLatticeIsUniformUpToTheEdges) {
  const ProjectedKernel k(kernels::KernelKind::cubic);
  SphSample p = lattice(16);
  EXPECT_GT(max_deviation(column_map(p, box_plane(64, 0), k), 1.0), 0.3);  // negative control
  SphSample w_too = p;
  add_periodic_images(p, unit_box(), k.radius(), false);
  const Map2D map = column_map(p, box_plane(64, 0), k);
  EXPECT_LT(max_deviation(map, 1.0), 2e-3);
  // Mass: the image holds exactly the box's mass (rho0 L^3 = 1) to rounding.
  EXPECT_NEAR(map.integral(), 1.0, 1e-9);
  add_periodic_images(w_too, unit_box(), k.radius(), true);
  EXPECT_GT(max_deviation(column_map(w_too, box_plane(64, 0), k), 1.0), 0.05);
}

TEST(Periodic, OnlyParticlesNearAFaceGetImages) {
  SphSample p;
  p.u = {0.0, 0.45, 0.45}, p.v = {0.0, 0.0, 0.45}, p.w = {0.0, 0.0, 0.0};
  p.m = {1, 1, 1}, p.h = {0.02, 0.05, 0.05};
  // The centre particle: none; one face: one image; an edge (u and v faces): three.
  EXPECT_EQ(add_periodic_images(p, unit_box(), 2.0, false), 4u);
  EXPECT_DOUBLE_EQ(p.u[3], 0.45 - 1.0);
  PeriodicBox bad = unit_box();
  bad.hi[0] = bad.lo[0];
  EXPECT_THROW(add_periodic_images(p, bad, 2.0, false), InputError);
}

}  // namespace
}  // namespace orbita::maps
