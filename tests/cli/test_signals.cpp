// SIGTERM/SIGINT during `orbita run` save the state and exit 0 with the command that continues
// the run; that command finishes to the state of an uninterrupted run. A second signal while the
// first is being handled ends the process at once. Real processes, signalled once stepping.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "background_process.hpp"
#include "compare_runs.hpp"
#include "run_process.hpp"

namespace fs = std::filesystem;
using orbita_test::Background;
using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;

namespace {

// Two bodies, a snapshot every ten orbits (2000 steps), stopping at a step count the signal comes
// well before (the signal is sent once the first scheduled snapshot is there, at step 2000; a run
// of 20 000 steps takes well under a second).
const std::vector<std::string> kSets = {"--set", "run.t_end=1e6",
                                        "--set", "output.snapshot_every=62.80187886225074",
                                        "--set", "run.max_steps=20000"};

std::vector<std::string> run_args(const fs::path& out) {
  std::vector<std::string> a{"run", scene("two_body.toml")};
  a.insert(a.end(), kSets.begin(), kSets.end());
  a.insert(a.end(), {"--threads", "1", "--out", out.string()});
  return a;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

}  // namespace

TEST(Signals, TermSavesStateAndResumeFinishesLikeAnUninterruptedRun) {
  const fs::path dir = scratch("signal_term");
  auto full = run_orbita(joined(run_args(dir / "full")));
  ASSERT_EQ(full.code, 0) << full.output;

  const fs::path out = dir / "split";
  Background run(run_args(out), dir / "split.log");
  ASSERT_TRUE(run.wait_for(out / "snapshot_0001.h5")) << run.output();  // it is stepping
  run.signal(SIGTERM);
  ASSERT_EQ(run.wait(), 0) << run.output();
  const std::string log = run.output();
  EXPECT_NE(log.find("orbita: interrupted at step "), std::string::npos) << log;
  const std::string hint = "orbita: continue with: orbita run " + scene("two_body.toml") + " " +
                           joined(kSets) + " --resume --out " + out.string() + "\n";
  ASSERT_NE(log.find(hint), std::string::npos) << log;

  // The command it names, as given.
  auto rest = run_orbita(joined(run_args(out)) + " --resume");
  ASSERT_EQ(rest.code, 0) << rest.output;
  orbita_test::expect_same_final_state(dir / "full", out);
}

TEST(Signals, SecondSignalEndsTheRunAtOnce) {
  const fs::path dir = scratch("signal_twice");
  const fs::path out = dir / "run";
  Background run(run_args(out), dir / "run.log");
  ASSERT_TRUE(run.wait_for(out / "snapshot_0001.h5")) << run.output();
  run.signal(SIGINT);
  run.signal(SIGTERM);
  EXPECT_EQ(run.wait(), 130) << run.output();
}
