// --resume takes the newest checkpoint that reads back whole: a cut-short newest snapshot is
// skipped with its reason, wall-clock checkpoint files restart bit-identically, and a damaged
// time series is set aside and started afresh. Two-body runs of half an orbit (100 steps).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compare_runs.hpp"
#include "orbita/io/checkpoint.hpp"
#include "orbita/io/timeseries.hpp"
#include "run_process.hpp"

namespace fs = std::filesystem;
using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;

namespace {

const std::string kOrbit = "run " + scene("two_body.toml") + " --set run.t_end=3.140093943112537";

// The uninterrupted reference run, shared by the tests below.
const fs::path& full_run() {
  static const fs::path dir = [] {
    fs::path d = scratch("resume_full") / "run";
    auto r = run_orbita(kOrbit + " --out " + d.string());
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  return dir;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(ResumeFallback, CutShortNewestSnapshotIsSkipped) {
  const fs::path dir = scratch("resume_cut") / "run";
  // Snapshots every 20 steps; stopping at step 70 writes snapshot_0004 there.
  auto part = run_orbita(kOrbit + " --set run.max_steps=70 --out " + dir.string());
  ASSERT_EQ(part.code, 0) << part.output;
  const fs::path newest = dir / "snapshot_0004.h5";
  ASSERT_TRUE(fs::exists(newest));
  fs::resize_file(newest, fs::file_size(newest) / 2);
  auto rest = run_orbita(kOrbit + " --resume --out " + dir.string());
  ASSERT_EQ(rest.code, 0) << rest.output;
  EXPECT_TRUE(contains(rest.output, "orbita: --resume: skipped snapshot_0004.h5: ")) << rest.output;
  EXPECT_TRUE(contains(rest.output, "continuing from " + (dir / "snapshot_0003.h5").string() +
                                        " (t = 1.88405637, step 60)"))
      << rest.output;
  orbita_test::expect_same_final_state(full_run(), dir);
}

TEST(ResumeFallback, WallClockCheckpointFilesRestartBitIdentically) {
  const fs::path dir = scratch("resume_wall") / "run";
  // Snapshots without checkpoints: only the checkpoint files (one a step here) can restart it.
  const std::string opts =
      " --set output.checkpoint=false --set output.checkpoint_every_wall=1e-9s";
  auto part = run_orbita(kOrbit + opts + " --set run.max_steps=70 --out " + dir.string());
  ASSERT_EQ(part.code, 0) << part.output;
  const auto files = orbita::io::list_checkpoint_files(dir);
  ASSERT_EQ(files.size(), 2u) << "only the last two are kept";
  EXPECT_EQ(files.back().filename(), "checkpoint_00000070.h5");
  auto rest = run_orbita(kOrbit + opts + " --resume --out " + dir.string());
  ASSERT_EQ(rest.code, 0) << rest.output;
  EXPECT_TRUE(contains(rest.output, "continuing from " + files.back().string() + " (t = "))
      << rest.output;
  orbita_test::expect_same_final_state(full_run(), dir);
}

TEST(ResumeFallback, DamagedTimeseriesIsSetAsideAndStartedAfresh) {
  const fs::path dir = scratch("resume_series") / "run";
  auto part = run_orbita(kOrbit + " --set run.max_steps=70 --out " + dir.string());
  ASSERT_EQ(part.code, 0) << part.output;
  fs::resize_file(dir / "timeseries.h5", 100);
  auto rest = run_orbita(kOrbit + " --resume --out " + dir.string());
  ASSERT_EQ(rest.code, 0) << rest.output;
  EXPECT_TRUE(contains(rest.output, (dir / "timeseries.h5").string() + " is damaged ("))
      << rest.output;
  EXPECT_TRUE(contains(rest.output, "kept as " + (dir / "timeseries.damaged.h5").string() +
                                        ", a new one starts at t = 2.19806576"))
      << rest.output;
  EXPECT_TRUE(fs::exists(dir / "timeseries.damaged.h5"));
  const auto fresh = orbita::io::read_timeseries(dir / "timeseries.h5");
  const auto full = orbita::io::read_timeseries(full_run() / "timeseries.h5");
  ASSERT_EQ(fresh.rows.size(), 31u);  // steps 70 to 100
  EXPECT_EQ(fresh.rows.front().time, full.rows[70].time);
  EXPECT_EQ(fresh.rows.back().time, full.rows.back().time);
  EXPECT_EQ(fresh.rows.back().total(), full.rows.back().total());
  orbita_test::expect_same_group(
      orbita::io::read_snapshot(orbita::io::list_snapshots(dir).back()).points,
      orbita::io::read_snapshot(orbita::io::list_snapshots(full_run()).back()).points, "bodies");
}

TEST(ResumeFallback, BadWallClockDurationIsBadInput) {
  const fs::path dir = scratch("resume_badwall");
  for (const char* bad : {"30minutes", "90", "-1h"}) {
    auto r = run_orbita(kOrbit + " --set output.checkpoint_every_wall=" + bad + " --out " +
                        dir.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "key 'output.checkpoint_every_wall'")) << r.output;
  }
}

TEST(ResumeFallback, GasRunRestartsBitIdenticallyFromACheckpointFile) {
  // SPH (Sod, 1000 particles): the checkpoint file of the last step taken carries the whole gas
  // state, like a snapshot's checkpoint.
  const fs::path dir = scratch("resume_gas");
  const std::string base = "run " + scene("sod.toml") + " --set setup.n_particles=1000";
  auto full = run_orbita(base + " --set run.max_steps=12 --out " + (dir / "full").string());
  ASSERT_EQ(full.code, 0) << full.output;
  const std::string opts =
      " --set output.checkpoint=false --set output.checkpoint_every_wall=1e-9s";
  auto part = run_orbita(base + opts + " --set run.max_steps=7 --out " + (dir / "split").string());
  ASSERT_EQ(part.code, 0) << part.output;
  auto rest = run_orbita(base + opts + " --set run.max_steps=12 --resume --out " +
                         (dir / "split").string());
  ASSERT_EQ(rest.code, 0) << rest.output;
  EXPECT_TRUE(
      contains(rest.output, "continuing from " + (dir / "split").string() + "/checkpoint_0000000"))
      << rest.output;
  orbita_test::expect_same_final_state(dir / "full", dir / "split");
}
