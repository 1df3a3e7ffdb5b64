// The same scene with the same thread count gives identical bytes in every dataset of the last
// snapshot and of timeseries.h5, for each kind of model (README, "Determinism"). The gas runs
// have more than 4000 particles, where the SPH loops go parallel (Hydro::kParallelMin).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "run_process.hpp"

namespace fs = std::filesystem;
using namespace orbita_test;

namespace {

// Runs `scene` twice with 2 threads and compares the outputs with compare_runs.py.
void expect_identical_runs(const std::string& name, const std::string& scene_and_sets) {
  if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0)
    GTEST_SKIP() << "python3-h5py is not installed (scripts/install-deps.sh installs it)";
  const fs::path dir = scratch("determinism_" + name);
  for (const char* run : {"a", "b"}) {
    const auto r =
        run_orbita("run " + scene_and_sets + " --threads 2 --out " + (dir / run).string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const std::string cmd = "/usr/bin/python3 " + std::string(ORBITA_SOURCE_DIR) +
                          "/tests/cli/compare_runs.py " + (dir / "a").string() + " " +
                          (dir / "b").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << name << ": the two runs differ (see above)";
  fs::remove_all(dir);
}

}  // namespace

TEST(Determinism, WisdomHolmanSolarSystem) {
  expect_identical_runs("wh", scene("solar_system.toml") + " --set run.max_steps=200");
}

TEST(Determinism, HybridIas15CloseEncounter) {
  expect_identical_runs("hybrid", scene("close_encounter.toml") + " --set run.max_steps=400");
}

TEST(Determinism, SphGlobalStepsSod) {
  expect_identical_runs("sod",
                        scene("sod.toml") + " --set setup.n_particles=6000 --set run.max_steps=5");
}

TEST(Determinism, SphGlobalStepsSedov) {
  expect_identical_runs(
      "sedov", scene("sedov.toml") + " --set setup.n_particles=4096 --set run.max_steps=5");
}

TEST(Determinism, SphIndividualStepsTreeGravityEvrard) {
  expect_identical_runs("evrard", scene("evrard_collapse.toml") +
                                      " --set setup.n_particles=4500 --set setup.lattice=cubic"
                                      " --set run.max_steps=3");
}

TEST(Determinism, DiscWithTwoPlanets) {
  expect_identical_runs("disc", scene("disc_two_planets.toml") +
                                    " --set setup.n_particles=4500 --set run.max_steps=3");
}

TEST(Determinism, CloudCollapseWithSinks) {
  expect_identical_runs("cloud", scene("cloud_collapse.toml") +
                                     " --set setup.n_particles=4500 --set run.max_steps=3");
}
