// Damaged snapshots: the checks of snapshot_check.hpp and the run scan that leaves them out.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lattice_runs.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/maps/snapshot_check.hpp"

namespace orbita::maps {
namespace {

namespace fs = std::filesystem;

io::Snapshot two_particles() {
  io::Snapshot s;
  s.gas.count = 2;
  auto add = [&](const char* name, int c, std::vector<double> v) {
    io::Dataset d;
    d.info.name = name;
    d.components = c;
    d.values = std::move(v);
    s.gas.fields.push_back(d);
  };
  add("Coordinates", 3, {0, 0, 0, 1, 1, 1});
  add("Masses", 1, {1, 1});
  add("SmoothingLength", 1, {0.5, 0.5});
  add("Density", 1, {1, 1});
  add("Pressure", 1, {1, 1});
  return s;
}

TEST(SnapshotCheck, DamageNamesTheDatasetAndRow) {
  io::Snapshot s = two_particles();
  EXPECT_EQ(snapshot_damage(s), "");
  s.gas.fields[4].values[1] = std::nan("");
  EXPECT_EQ(snapshot_damage(s), "PartType0/Pressure has a non-finite value in row 1");
  s = two_particles();
  s.gas.fields[0].values[3] = INFINITY;
  EXPECT_EQ(snapshot_damage(s), "PartType0/Coordinates has a non-finite value in row 1");
  s = two_particles();
  s.gas.fields[2].values[0] = -1;
  EXPECT_EQ(snapshot_damage(s), "PartType0/SmoothingLength is not positive in row 0");
  s = two_particles();
  s.gas.fields.erase(s.gas.fields.begin() + 2);
  EXPECT_EQ(snapshot_damage(s), "PartType0 has no SmoothingLength dataset");
}

TEST(SnapshotCheck, ExceptionReasonNamesForeignTypes) {
  EXPECT_EQ(exception_reason(FileError("f.h5: missing group Header")),
            "f.h5: missing group Header");
  EXPECT_EQ(exception_reason(std::length_error("vector::reserve")),
            "std::length_error: vector::reserve");
}

// A truncated copy of a good snapshot beside it: the scan keeps the good one and reports the
// other (without a report, the scan fails naming the file).
TEST(SnapshotCheck, ScanLeavesOutAndReportsADamagedSnapshot) {
  testing::Lattice l;
  l.n = {4, 4, 4};
  l.d = 0.25;
  const fs::path good = testing::write_lattice_run("scan_damaged", l, testing::periodic_domain(l));
  const fs::path bad = good.parent_path() / "snapshot_0001.h5";
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(bad, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  std::vector<std::pair<fs::path, std::string>> reports;
  const RunScan r =
      scan_run({good, bad}, {}, Axis::z,
               [&](const fs::path& p, const std::string& w) { reports.emplace_back(p, w); });
  ASSERT_EQ(r.snapshots.size(), 1u);
  EXPECT_EQ(r.snapshots[0], good);
  EXPECT_EQ(r.labels, std::vector<std::string>{"0000"});
  EXPECT_TRUE(r.has_gas);
  EXPECT_EQ(r.gas_fields.size(), 8u);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].first, bad);
  EXPECT_FALSE(reports[0].second.empty());
  try {
    scan_run({good, bad}, {}, Axis::z);
    FAIL() << "damaged snapshot accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

// Dark matter and stars: non-finite values and missing Coordinates or Masses are damage too.
TEST(SnapshotCheck, CollisionlessGroupsAreChecked) {
  io::Snapshot s;
  s.stars.count = 1;
  io::Dataset x, m;
  x.info.name = "Coordinates", x.components = 3, x.values = {0, 0, 0};
  m.info.name = "Masses", m.components = 1, m.values = {1};
  s.stars.fields = {x, m};
  EXPECT_EQ(snapshot_damage(s), "");
  s.stars.fields[0].values[1] = NAN;
  EXPECT_EQ(snapshot_damage(s), "PartType4/Coordinates has a non-finite value in row 0");
  s.stars.fields = {x};
  EXPECT_EQ(snapshot_damage(s), "PartType4 has no Masses dataset");
  s.stars = {};
  s.dark_matter.count = 1;
  s.dark_matter.fields = {m};
  EXPECT_EQ(snapshot_damage(s), "PartType1 has no Coordinates dataset");
}

}  // namespace
}  // namespace orbita::maps
