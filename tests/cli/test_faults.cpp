// Faults during a run: a non-finite state or an energy error past run.max_energy_error stops the
// run within a step naming the particle, the field, the time, the step and the last good
// checkpoint (kept whole; the bad state goes to failed_state.h5); a failed write names the file
// and leaves the earlier files whole; an output directory that cannot be made is bad input
// naming the key or option.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "run_process.hpp"

namespace fs = std::filesystem;
using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;

namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Two bodies 1e-160 apart: the first force overflows, the first step makes the state infinite.
const char* kCollapse = R"([run]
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
position = [1e-160, 0, 0]
velocity = [0, 0, 0]
)";

}  // namespace

TEST(Faults, NonFiniteBodyStopsTheRunNamingItAndTheLastCheckpoint) {
  const fs::path dir = scratch("fault_nan");
  const auto f = orbita_test::write_file(dir / "collapse.toml", kCollapse);
  const fs::path out = dir / "out";
  auto r = run_orbita("run " + f.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "orbita: run failed: body ")) << r.output;
  EXPECT_TRUE(contains(r.output, " at t = 0.01, step 1; the last good checkpoint is " +
                                     (out / "snapshot_0000.h5").string() + " (t = 0, step 0); " +
                                     "the failed state is in " +
                                     (out / "failed_state.h5").string()))
      << r.output;
  EXPECT_EQ(orbita::io::list_snapshots(out).size(), 1u);
  EXPECT_EQ(orbita::io::read_snapshot(out / "snapshot_0000.h5").time, 0.0);
  EXPECT_EQ(orbita::io::read_snapshot(out / "failed_state.h5").step, 1u);
}

TEST(Faults, EnergyErrorPastTheBoundStopsTheRun) {
  const fs::path dir = scratch("fault_energy");
  const std::string base = "run " + scene("two_body.toml") + " --set run.max_steps=50";
  auto ok = run_orbita(base + " --set run.max_energy_error=1e-6 --out " + (dir / "ok").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  // Wisdom-Holman keeps two bodies' energy to round-off, which is past 1e-300.
  auto r = run_orbita(base + " --set run.max_energy_error=1e-300 --set output.timeseries_every=7" +
                      " --out " + (dir / "bad").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "orbita: run failed: energy error |dE/E0| = ")) << r.output;
  EXPECT_TRUE(contains(r.output, "exceeds run.max_energy_error = 1.000e-300 at t = ")) << r.output;
  EXPECT_TRUE(contains(
      r.output, "the last good checkpoint is " + (dir / "bad" / "snapshot_0000.h5").string()))
      << r.output;
}

TEST(Faults, UncreatableOutputDirectoryIsBadInputNamingTheOption) {
  const fs::path dir = scratch("fault_dir");
  const auto file = orbita_test::write_file(dir / "plain_file", "not a directory\n");
  auto r = run_orbita("run " + scene("two_body.toml") + " --out " + (file / "sub").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "orbita: error: --out " + (file / "sub").string() +
                                     ": cannot create the output directory: Not a directory"))
      << r.output;
  const auto s = orbita_test::write_file(
      dir / "s.toml", "[run]\nt_end = 1\n[output]\ndir = \"" + (file / "sub").string() +
                          "\"\n[nbody]\ndt = 0.01\n[[bodies]]\nname = \"A\"\nmass = 1.0\n");
  r = run_orbita("run " + s.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "orbita: error: [output] dir = \"" + (file / "sub").string() +
                                     "\" (" + s.string() + ":4): cannot create the output"))
      << r.output;
  EXPECT_FALSE(fs::exists(file / "sub"));
}

TEST(Faults, ReadOnlyOutputDirectoryIsBadInput) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a mode-0555 directory";
  const fs::path dir = scratch("fault_readonly") / "out";
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0555);
  auto r = run_orbita("run " + scene("two_body.toml") + " --out " + dir.string());
  ::chmod(dir.c_str(), 0755);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--out " + dir.string() +
                                     ": the output directory is not writable: Permission denied"))
      << r.output;
}

TEST(Faults, FileSizeLimitFailsTheRunAndKeepsEarlierFilesWhole) {
  const fs::path dir = scratch("fault_ulimit");
  const fs::path out = dir / "out";
  // 3000 blocks of 512 bytes: the time series (64 KiB chunks for each of its 17 columns)
  // outgrows it after some of the ten snapshots are written.
  const std::string cmd = "env -u DISPLAY OMP_NUM_THREADS=2 sh -c 'ulimit -f 3000; exec " +
                          std::string(ORBITA_EXE) + " run " + scene("two_body.toml") +
                          " --set run.t_end=300 --set output.snapshot_every=30 --out " +
                          out.string() + "' 2>&1";
  orbita_test::Result r;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal: " << r.output;
  EXPECT_EQ(WEXITSTATUS(status), 1) << r.output;
  EXPECT_TRUE(contains(r.output, "orbita: run failed: cannot write ")) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "the snapshots written before it are whole; the last good "
                       "checkpoint is "))
      << r.output;
  const auto snaps = orbita::io::list_snapshots(out);
  ASSERT_GE(snaps.size(), 2u) << r.output;
  for (const auto& s : snaps) {
    auto info = run_orbita("info " + s.string());
    EXPECT_EQ(info.code, 0) << s << info.output;
  }
  ASSERT_LT(snaps.size(), 11u) << "the limit was never reached";
  // The time series reads back and reaches the last snapshot (resume truncates it there).
  const auto series = orbita::io::read_timeseries(out / "timeseries.h5");
  ASSERT_FALSE(series.rows.empty());
  EXPECT_GE(series.rows.back().time, orbita::io::read_snapshot(snaps.back()).time);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}
