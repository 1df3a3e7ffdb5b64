// The runner's time limits, with a stand-in for the orbita executable: a shell script that ends at
// once for the reference row and sleeps for the row named "slow", so only the limits stop it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <vector>

#include "../cli/run_process.hpp"
#include "orbita/compare/runner.hpp"

namespace {

using orbita::compare::Parallelism;
using orbita::compare::RunOutcome;
using orbita::compare::RunRequest;

// `exe run SCENE --out DIR ...`: $4 is the run directory, named after the request.
std::filesystem::path stand_in(const std::filesystem::path& dir, const char* reference_exit) {
  const auto exe = orbita_test::write_file(
      dir / "fake_orbita.sh", std::string("#!/bin/sh\ncase \"$4\" in\n  *slow) exec sleep 60 ;;\n"
                                          "  *) sleep 0.2; exit ") +
                                  reference_exit + " ;;\nesac\n");
  ::chmod(exe.c_str(), 0755);
  return exe;
}

std::vector<RunOutcome> run_pair(const std::filesystem::path& dir, const char* reference_exit,
                                 Parallelism p) {
  const std::vector<RunRequest> requests = {{"reference", {}}, {"slow", {}}};
  return orbita::compare::run_all(stand_in(dir, reference_exit), dir / "scene.toml", requests, dir,
                                  p, nullptr);
}

TEST(CompareRunner, SlowVariantStoppedRelativeToTheReferenceRow) {
  const auto dir = orbita_test::scratch("compare_runner_relative");
  Parallelism p;
  p.at_once = 2;
  p.timeout = 600;
  p.relative_timeout = 5;  // 5 x ~0.2 s, floored at 0.5 s: the slow row stops after ~1 s
  p.relative_floor = 0.5;
  const auto out = run_pair(dir, "0", p);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].ok);
  EXPECT_FALSE(out[0].stopped);
  EXPECT_TRUE(out[1].stopped);
  EXPECT_LT(out[1].wall_seconds, 30.0) << "the 600 s limit, not the relative one, stopped it";
  EXPECT_GE(out[1].wall_seconds, 0.5);
}

TEST(CompareRunner, FailedReferenceLeavesTheAbsoluteLimit) {
  const auto dir = orbita_test::scratch("compare_runner_absolute");
  Parallelism p;
  p.at_once = 2;
  p.timeout = 3;
  p.relative_timeout = 5;
  p.relative_floor = 0.5;
  const auto out = run_pair(dir, "1", p);  // the reference fails: no relative limit
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].ok);
  EXPECT_EQ(out[0].exit_code, 1);
  EXPECT_TRUE(out[1].stopped);
  EXPECT_GE(out[1].wall_seconds, 3.0);
  EXPECT_LT(out[1].wall_seconds, 30.0);
}

}  // namespace
