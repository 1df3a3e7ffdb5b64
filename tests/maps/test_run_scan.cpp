// The run scan: the periodic box comes from the snapshots' /Header domain, and fixes the view.
#include <gtest/gtest.h>

#include "lattice_runs.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/run_scan.hpp"

namespace orbita::maps {
namespace {

using testing::Lattice;

// A periodic cube: the box in (u, v, w) of the line of sight, the view exactly its face and the
// grid depth its depth.
TEST(RunScan, PeriodicBoxComesFromTheSnapshotDomain) {
  const Lattice l;
  const auto path = testing::write_lattice_run("scan_periodic", l, testing::periodic_domain(l));
  const RunScan scan = scan_run({path}, io::Timeseries{}, Axis::z);
  EXPECT_TRUE(scan.has_gas);
  ASSERT_TRUE(scan.box.has_value());
  for (int d = 0; d < 3; ++d) {
    EXPECT_DOUBLE_EQ(scan.box->lo[d], -0.5);
    EXPECT_DOUBLE_EQ(scan.box->hi[d], 0.5);
    EXPECT_TRUE(scan.box->periodic[d]);
  }
  EXPECT_DOUBLE_EQ(scan.extent.x0, -0.5);
  EXPECT_DOUBLE_EQ(scan.extent.x1, 0.5);
  EXPECT_DOUBLE_EQ(scan.extent.y0, -0.5);
  EXPECT_DOUBLE_EQ(scan.extent.y1, 0.5);
  EXPECT_DOUBLE_EQ(scan.depth[0], -0.5);
  EXPECT_DOUBLE_EQ(scan.depth[1], 0.5);
  EXPECT_EQ(scan.labels, (std::vector<std::string>{"0000"}));
}

// A tube [-0.5, 0.5) x [-0.125, 0.125)^2 seen along x: u = y, v = z, w = x. Not square in the
// image plane along z, so the view is then the padded gas extent, not the box.
TEST(RunScan, BoxAxesFollowTheLineOfSight) {
  Lattice l;
  l.n = {32, 8, 8}, l.d = 1.0 / 32, l.lo = {-0.5, -0.125, -0.125};
  const auto path = testing::write_lattice_run("scan_tube", l, testing::periodic_domain(l));
  const RunScan along_x = scan_run({path}, io::Timeseries{}, Axis::x);
  ASSERT_TRUE(along_x.box.has_value());
  EXPECT_DOUBLE_EQ(along_x.box->lo[0], -0.125);  // y
  EXPECT_DOUBLE_EQ(along_x.box->hi[1], 0.125);   // z
  EXPECT_DOUBLE_EQ(along_x.box->lo[2], -0.5);    // x, the line of sight
  EXPECT_DOUBLE_EQ(along_x.extent.x0, -0.125);   // the square face is the view
  const RunScan along_z = scan_run({path}, io::Timeseries{}, Axis::z);
  ASSERT_TRUE(along_z.box.has_value());
  EXPECT_LT(along_z.extent.x0, -0.5);  // padded beyond the box
  EXPECT_DOUBLE_EQ(along_z.extent.x1 - along_z.extent.x0, along_z.extent.y1 - along_z.extent.y0);
}

// An open domain in the header means no box, whatever the scene's setup says: a uniform-box
// scene without a periodic domain gets no periodic images, also when the header's bounds are
// unset (lo = hi = 0: the box is never guessed from the setup's parameters).
TEST(RunScan, OpenDomainHasNoBoxWhateverTheSetup) {
  const Lattice l;
  Domain open;
  open.lo = l.lo, open.hi = l.hi();
  for (const Domain& d : {open, Domain{}}) {
    const auto path = testing::write_lattice_run(
        "scan_open", l, d,
        {{"sph.kernel", "\"cubic\""}, {"setup.type", "\"uniform\""}, {"setup.dim", "3"}});
    const RunScan scan = scan_run({path}, io::Timeseries{}, Axis::z);
    EXPECT_TRUE(scan.has_gas);
    EXPECT_FALSE(scan.box.has_value()) << "domain hi " << d.hi[0];
    // The view: the 0.5 %..99.5 % quantiles of the gas padded by 10 % on each side.
    EXPECT_GT(scan.extent.x1, 0.5);
    EXPECT_LT(scan.extent.x0, -0.5);
  }
}

TEST(RunScan, KernelFromTheScene) {
  const Lattice l;
  const auto path = testing::write_lattice_run("scan_kernel", l, testing::periodic_domain(l),
                                               {{"sph.kernel", "\"wendland_c4\""}});
  EXPECT_EQ(scan_run({path}, io::Timeseries{}, Axis::z).kernel, kernels::KernelKind::wendland_c4);
}

}  // namespace
}  // namespace orbita::maps
