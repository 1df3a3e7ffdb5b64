// A scene's problems are reported together: every bad value, every failed cross-key check and
// every unknown key of one file in one message, each with file:line and key; physically invalid
// scenes are refused before any step.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/sim/run.hpp"
#include "orbita/test_support/scratch.hpp"

namespace {

// Writes `text` to a scene file and returns the message load_scene refuses it with.
std::string problems_of(const std::string& text, const std::string& name = "scene.toml") {
  const auto dir = orbita_test::scratch_root() / "scene_problems";
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  try {
    orbita::sim::load_scene(file, {});
  } catch (const orbita::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the scene was accepted:\n" << text;
  return {};
}

bool has(const std::string& msg, const std::string& part) {
  return msg.find(part) != std::string::npos;
}

const char* kTwoBody = R"([run]
t_end = 1.0
[nbody]
dt = 0.01
[[bodies]]
name = "Sun"
mass = 1.0
[[bodies]]
name = "Earth"
mass = 3e-6
a = 1.0
)";

}  // namespace

TEST(SceneProblems, MisspelledKeyIsReportedBesideTheCheckItBreaks) {
  // `d_t` for `dt`: the fixed-step check fails because dt is absent, and the unknown key says why.
  const std::string msg = problems_of(R"([run]
t_end = 1.0
[nbody]
d_t = 0.01
[[bodies]]
name = "Sun"
mass = 1.0
)");
  EXPECT_TRUE(has(msg, "2 problems in")) << msg;
  EXPECT_TRUE(has(msg, "key 'nbody.dt': a fixed-step integrator needs dt > 0")) << msg;
  EXPECT_TRUE(has(msg, "scene.toml:4: key 'nbody.d_t': unknown key; did you mean 'nbody.dt'?"))
      << msg;
}

TEST(SceneProblems, ThreeProblemsInThreeTablesInOneMessage) {
  const std::string msg = problems_of(R"([run]
t_end = -1
[output]
snapshot_evry = 0.1
[nbody]
dt = 0.01
corrector = 4
[[bodies]]
name = "Sun"
mass = 1.0
)");
  EXPECT_TRUE(has(msg, "3 problems in")) << msg;
  EXPECT_TRUE(has(msg, "scene.toml:2: key 'run.t_end': must be > 0")) << msg;
  EXPECT_TRUE(has(msg, "scene.toml:7: key 'nbody.corrector': must be one of 0, 3, 5, 7, 11, 17"))
      << msg;
  EXPECT_TRUE(has(msg,
                  "scene.toml:4: key 'output.snapshot_evry': unknown key; did you mean "
                  "'output.snapshot_every'?"))
      << msg;
}

TEST(SceneProblems, GasSceneProblemsAcrossTables) {
  const std::string msg = problems_of(R"([run]
t_end = 0.1
[setup]
type = "sod"
n_particles = "many"
[eos]
gamma = 1.0
[sph]
kernel = "cubik"
)");
  EXPECT_TRUE(has(msg, "3 problems in")) << msg;
  EXPECT_TRUE(has(msg, "key 'setup.n_particles': expected an integer")) << msg;
  EXPECT_TRUE(has(msg, "key 'eos.gamma': must be > 1")) << msg;
  EXPECT_TRUE(has(msg, "key 'sph.kernel': unknown choice \"cubik\"")) << msg;
  EXPECT_TRUE(has(msg, "did you mean \"cubic\"")) << msg;
}

TEST(SceneProblems, PhysicallyInvalidScenesAreRefused) {
  auto with = [](const std::string& extra) { return std::string(kTwoBody) + extra; };
  EXPECT_TRUE(has(problems_of(with("e = 1.5\n")), "a hyperbolic orbit (e > 1) needs a < 0"));
  EXPECT_TRUE(has(problems_of(with("e = 1.0\n")), "parabolic orbits (e = 1)"));
  EXPECT_TRUE(has(problems_of(with("e = -0.1\n")), "key 'bodies[1].e': must be >= 0"));
  EXPECT_TRUE(
      has(problems_of(std::string(kTwoBody) + "[[bodies]]\nname = \"Moon\"\nmass = -1\n"
                                              "position = [2, 0, 0]\nvelocity = [0, 1, 0]\n"),
          "key 'bodies[2].mass': must be >= 0"));
  // Touching or coincident bodies.
  const std::string touching = R"([run]
t_end = 1.0
[nbody]
dt = 0.01
[[bodies]]
name = "A"
mass = 1.0
radius = 0.6
[[bodies]]
name = "B"
mass = 1.0
radius = 0.6
position = [1, 0, 0]
velocity = [0, 1, 0]
)";
  const std::string m = problems_of(touching);
  EXPECT_TRUE(has(m, "key 'bodies[1].radius': overlaps body 0 ('A')")) << m;
  std::string same = touching;
  same.replace(same.find("[1, 0, 0]"), 9, "[0, 0, 0]");
  EXPECT_TRUE(has(problems_of(same), "at the same position as body 0 ('A')"));
  // The central body needs mass; a negative time step or end time is refused.
  std::string no_mass = kTwoBody;
  no_mass.replace(no_mass.find("mass = 1.0"), 10, "mass = 0.0");
  EXPECT_TRUE(has(problems_of(no_mass), "body 0 is the central body and needs mass > 0"));
  std::string bad_dt = kTwoBody;
  bad_dt.replace(bad_dt.find("dt = 0.01"), 9, "dt = -0.01");
  EXPECT_TRUE(has(problems_of(bad_dt), "key 'nbody.dt': must be >= 0"));
}

TEST(SceneProblems, ParticleCountTheSetupCannotMake) {
  // Twice what this machine's memory holds at ~700 B per particle (at most the key's 1e9).
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGESIZE);
  const auto n = static_cast<long long>(std::min(1e9, 2.0 * memory / 700.0));
  const std::string msg = problems_of(R"([run]
t_end = 0.1
[setup]
type = "sedov"
n_particles = )" + std::to_string(n) + "\n");
  EXPECT_TRUE(has(msg, "key 'setup.n_particles': " + std::to_string(n) + " particles need about"))
      << msg;
}
