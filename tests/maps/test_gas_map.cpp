// The gas map of a snapshot: a periodic lattice's grid and column map are uniform up to the box
// faces, pixels outside a periodic box are empty, and the 3D grid's size and memory check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lattice_runs.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/gas_map.hpp"
#include "orbita/maps/grid_shape.hpp"

namespace orbita::maps {
namespace {

using testing::Lattice;

// Grid mode on the periodic cube [-0.5, 0.5)^3: the grid is the box (cubic cells, its depth the
// box depth) and uniform to its faces within the 2e-3 summation error of the cubic kernel at
// h = 1.5 spacing (test_periodic.cpp); without the images the faces would fall to ~0.5.
TEST(GasMap, GridOfAPeriodicLatticeIsTheUniformBox) {
  const Lattice l;
  const auto path = testing::write_lattice_run("grid_periodic", l, testing::periodic_domain(l));
  const RunScan scan = scan_run({path}, io::Timeseries{}, Axis::z);
  MapOptions o;
  o.mode = Mode::grid;
  o.resolution = 32;
  const ProjectedKernel k(scan.kernel);
  const GasMap g = gas_map(io::read_snapshot(path), o, scan, k);
  ASSERT_TRUE(g.grid.has_value());
  EXPECT_EQ(g.grid->n, (std::array<int, 3>{32, 32, 32}));
  double worst = 0;
  for (double x : g.grid->v) worst = std::max(worst, std::abs(x - 1.0));
  EXPECT_LT(worst, 2e-3);
  EXPECT_EQ(g.map.nx, 32);  // the middle layer
  EXPECT_EQ(g.map.v.size(), 32u * 32u);
  EXPECT_NE(g.title.find("grid 32^2 x 32"), std::string::npos) << g.title;
}

// A tube [-0.5, 0.5) x [-0.125, 0.125)^2 seen along z: the view is wider than the box in v, so
// pixels outside the box are cleared; inside, the column density is rho0 L_z = 0.25 up to the
// faces (periodic images in the image plane).
TEST(GasMap, ColumnOfAPeriodicTubeIsEmptyOutsideTheBox) {
  Lattice l;
  l.n = {32, 8, 8}, l.d = 1.0 / 32, l.lo = {-0.5, -0.125, -0.125};
  const auto path = testing::write_lattice_run("column_tube", l, testing::periodic_domain(l));
  const RunScan scan = scan_run({path}, io::Timeseries{}, Axis::z);
  MapOptions o;
  o.resolution = 64;
  const ProjectedKernel k(scan.kernel);
  const GasMap g = gas_map(io::read_snapshot(path), o, scan, k);
  const Map2D& m = g.map;
  std::size_t inside = 0, outside = 0;
  double worst = 0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double u = m.x0 + (i + 0.5) * m.dx(), v = m.y0 + (j + 0.5) * m.dy();
      if (std::abs(u) > 0.5 || std::abs(v) > 0.125) {
        EXPECT_EQ(m.at(i, j), 0.0) << "pixel " << i << ", " << j;
        ++outside;
      } else {
        worst = std::max(worst, std::abs(m.at(i, j) / 0.25 - 1));
        ++inside;
      }
    }
  EXPECT_GT(inside, 500u);
  EXPECT_GT(outside, 2000u);
  EXPECT_LT(worst, 2e-3);
  EXPECT_NE(g.title.find("Column density"), std::string::npos) << g.title;
}

TEST(GasMap, ParticleViewsAreNotMaps) {
  const Lattice l;
  const auto path = testing::write_lattice_run("no_map", l, testing::periodic_domain(l));
  const RunScan scan = scan_run({path}, io::Timeseries{}, Axis::z);
  const io::Snapshot s = io::read_snapshot(path);
  MapOptions o;
  o.mode = Mode::view3d;
  EXPECT_THROW(gas_map(s, o, scan, ProjectedKernel(scan.kernel)), InputError);
  std::vector<std::array<double, 3>> uvw;
  const std::vector<double> rho = particle_values(s, o, uvw);
  EXPECT_EQ(rho.size(), uvw.size());
  EXPECT_EQ(rho.size(), 16u * 16u * 16u);
}

// Automatic grid sides (grid min(resolution, 256), volume 128) or the asked one; cubic cells.
TEST(GridShape, SidesAndDepth) {
  RunScan scan;
  scan.extent = {-1, 1, -1, 1, true};
  scan.w0 = 0;
  scan.depth = {-0.5, 0.5};
  MapOptions o;
  o.mode = Mode::grid;
  o.resolution = 512;
  EXPECT_EQ(grid_shape(o, scan).n, (std::array<int, 3>{256, 256, 128}));
  o.mode = Mode::volume;
  EXPECT_EQ(grid_shape(o, scan).n, (std::array<int, 3>{128, 128, 64}));
  o.grid_side = 48;
  const Grid3D g = grid_shape(o, scan);
  EXPECT_EQ(g.n, (std::array<int, 3>{48, 48, 24}));
  EXPECT_DOUBLE_EQ(g.spacing(0), g.spacing(2));
}

TEST(GridShape, MemoryCheckNamesTheOption) {
  // 8 bytes x cells x (threads + 1) buffers, twice with Shepard.
  EXPECT_EQ(check_grid_memory(1000, false, 2, 1 << 20), 24000u);
  EXPECT_EQ(check_grid_memory(1000, true, 2, 1 << 20), 48000u);
  try {
    check_grid_memory(std::size_t(1) << 30, false, 2, std::size_t(1) << 30);
    ADD_FAILURE() << "a grid over the limit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--grid-side"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orbita::maps
