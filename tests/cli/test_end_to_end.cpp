// The two-body scene through the whole pipeline: run -> snapshots + time series -> (render).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "run_process.hpp"

namespace fs = std::filesystem;
using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;

namespace {

// One shared run of the default scene for the tests below.
const fs::path& two_body_run() {
  static const fs::path dir = [] {
    fs::path d = scratch("two_body") / "run";
    auto r = run_orbita("run " + scene("two_body.toml") + " --out " + d.string());
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  return dir;
}

}  // namespace

TEST(EndToEnd, TwoBodyWritesSnapshotsOnSchedule) {
  const auto snaps = orbita::io::list_snapshots(two_body_run());
  // t_end = 5 periods, a snapshot every P/10, plus t = 0: 51 files.
  ASSERT_EQ(snaps.size(), 51u);
  const auto first = orbita::io::read_snapshot(snaps.front());
  const auto last = orbita::io::read_snapshot(snaps.back());
  EXPECT_EQ(first.time, 0.0);
  EXPECT_NEAR(last.time, 31.400939431125373, 1e-9);  // 5 periods
  EXPECT_EQ(last.points.count, 2u);
  EXPECT_EQ(last.points.names[1], "Planet");
  EXPECT_EQ(last.units.name, "solar");
  EXPECT_FALSE(last.scene_toml.empty());
  EXPECT_EQ(last.parameter("nbody.integrator"), "\"wh\"");
  // The resolved scene carries defaults the file did not set.
  EXPECT_FALSE(last.parameter("nbody.corrector").empty());
}

TEST(EndToEnd, TwoBodyOrbitClosesAndConservesEnergy) {
  const auto snaps = orbita::io::list_snapshots(two_body_run());
  const auto first = orbita::io::read_snapshot(snaps.front());
  const auto last = orbita::io::read_snapshot(snaps.back());
  const auto* p0 = first.points.find("Coordinates");
  const auto* p1 = last.points.find("Coordinates");
  ASSERT_TRUE(p0 && p1);
  // After exactly 5 periods the planet is back where it started. WH's drift is the exact Kepler
  // solution for two bodies, so only round-off accumulates over 1000 steps (~1e-12 of a).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1->values[3 + k], p0->values[3 + k], 1e-10);

  const auto ts = orbita::io::read_timeseries(two_body_run() / "timeseries.h5");
  ASSERT_EQ(ts.rows.size(), 1001u);  // a row per step plus t = 0
  double worst = 0;
  for (const auto& row : ts.rows)
    worst = std::max(worst, std::abs(row.total() / ts.rows.front().total() - 1));
  EXPECT_LT(worst, 1e-12);  // exact to round-off
  // Elements stay those of the scene: a = 1, e = 0.6 (heliocentric osculating elements).
  EXPECT_NEAR(ts.semi_major_axis.back()[1], 1.0, 1e-11);
  EXPECT_NEAR(ts.eccentricity.back()[1], 0.6, 1e-11);
}

TEST(EndToEnd, InfoDescribesOutputs) {
  auto r = run_orbita("info " + (two_body_run() / "snapshot_0003.h5").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("PartType5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Planet"), std::string::npos) << r.output;
  r = run_orbita("info " + (two_body_run() / "timeseries.h5").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1001 rows"), std::string::npos) << r.output;
}

TEST(EndToEnd, SnapshotOpensInH5pyWithEveryDataset) {
  if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0)
    GTEST_SKIP() << "python3-h5py is not installed (scripts/install-deps.sh installs it)";
  const std::string script = std::string(ORBITA_SOURCE_DIR) + "/tests/cli/check_snapshot.py";
  const std::string cmd = "/usr/bin/python3 " + script + " " +
                          (two_body_run() / "snapshot_0001.h5").string() + " " +
                          (two_body_run() / "timeseries.h5").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(EndToEnd, ResumeIsBitIdentical) {
  const fs::path dir = scratch("resume");
  const std::string base = "run " + scene("two_body.toml") + " --set run.t_end=6.280187886225074";
  auto full = run_orbita(base + " --out " + (dir / "full").string());
  ASSERT_EQ(full.code, 0) << full.output;
  // Stop after 130 steps (the last snapshot with a checkpoint is at step 120), then resume.
  auto part = run_orbita(base + " --set run.max_steps=130 --out " + (dir / "split").string());
  ASSERT_EQ(part.code, 0) << part.output;
  auto rest = run_orbita(base + " --resume --out " + (dir / "split").string());
  ASSERT_EQ(rest.code, 0) << rest.output;
  const auto a = orbita::io::read_snapshot(orbita::io::list_snapshots(dir / "full").back());
  const auto b = orbita::io::read_snapshot(orbita::io::list_snapshots(dir / "split").back());
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.points.find("Coordinates")->values, b.points.find("Coordinates")->values);
  EXPECT_EQ(a.points.find("Velocities")->values, b.points.find("Velocities")->values);
  const auto ta = orbita::io::read_timeseries(dir / "full" / "timeseries.h5");
  const auto tb = orbita::io::read_timeseries(dir / "split" / "timeseries.h5");
  ASSERT_EQ(ta.rows.size(), tb.rows.size());
  for (std::size_t r = 0; r < ta.rows.size(); ++r) {
    EXPECT_EQ(ta.rows[r].time, tb.rows[r].time);
    EXPECT_EQ(ta.rows[r].total(), tb.rows[r].total());
  }
}

TEST(EndToEnd, ResumeWithoutCheckpointIsBadInput) {
  const fs::path dir = scratch("noresume");
  auto r = run_orbita("run " + scene("two_body.toml") + " --resume --out " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("checkpoint"), std::string::npos) << r.output;
}

TEST(EndToEnd, DivergingRunExitsOne) {
  // Two bodies 1e-150 apart (coincident ones are refused as bad input): the first kick is 1e300,
  // the energy overflows; the run must stop with a failure (exit 1) and a message, not
  // crash or write garbage silently.
  const fs::path dir = scratch("diverge");
  const auto f = orbita_test::write_file(dir / "bad.toml", R"([run]
t_end = 1.0
[nbody]
integrator = "leapfrog"
dt = 0.01
[[bodies]]
name = "A"
mass = 1.0
position = [0, 0, 0]
velocity = [0, 0, 0]
[[bodies]]
name = "B"
mass = 1.0
position = [1e-150, 0, 0]
velocity = [0, 0, 0]
)");
  auto r = run_orbita("run " + f.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 1) << r.output;
  // The state check after the step names the body and the field (tests/cli/test_faults.cpp).
  EXPECT_NE(r.output.find("run failed: body 1 (A): position = inf at t = 0.01, step 1"),
            std::string::npos)
      << r.output;
}

TEST(EndToEnd, SnapshotHeaderRecordsThePeriodicBox) {
  // The Sedov box is the unit cube, periodic on every axis; N-body runs are open 3D domains.
  const fs::path d = scratch("sedov_box") / "run";
  auto r = run_orbita("run " + scene("sedov.toml") + " --out " + d.string() +
                      " --set setup.n_particles=512 --set run.t_end=0.001");
  ASSERT_EQ(r.code, 0) << r.output;
  const orbita::io::Snapshot s = orbita::io::read_snapshot(d / "snapshot_0000.h5");
  EXPECT_EQ(s.domain.dim, 3);
  for (int a = 0; a < 3; ++a) {
    EXPECT_TRUE(s.domain.periodic[a]) << "axis " << a;
    EXPECT_NEAR(s.domain.hi[a] - s.domain.lo[a], 1.0, 1e-12) << "axis " << a;
  }
  const orbita::io::Snapshot nb = orbita::io::read_snapshot(two_body_run() / "snapshot_0001.h5");
  EXPECT_FALSE(nb.domain.any_periodic());
}

// The cost line at the end of a run: particle-steps (bodies x steps for the N-body driver),
// their rate, and the peak memory.
TEST(EndToEnd, RunPrintsParticleStepsAndPeakMemory) {
  const fs::path d = scratch("two_body_cost") / "run";
  auto r = run_orbita("run " + scene("two_body.toml") + " --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::smatch steps, cost;
  ASSERT_TRUE(std::regex_search(r.output, steps, std::regex(R"(orbita: (\d+) steps to t)")))
      << r.output;
  ASSERT_TRUE(std::regex_search(
      r.output, cost,
      std::regex(R"(orbita: (\S+) particle-steps per second \((\d+) in (\S+) s\); peak memory )"
                 R"((\S+) GiB)")))
      << r.output;
  EXPECT_EQ(std::stoull(cost[2].str()), 2 * std::stoull(steps[1].str()));  // two bodies
  EXPECT_GT(std::stod(cost[1].str()), 0.0);
  const double gib = std::stod(cost[4].str());
  EXPECT_GT(gib, 0.001);  // at least the executable and its libraries
  EXPECT_LT(gib, 4.0);
}
