// The CLI contract: exit 0 on success, 2 on bad input (scene, option or file), 1 on a failed run;
// messages name the file, the line and the key.
#include <gtest/gtest.h>

#include "run_process.hpp"

using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;
using orbita_test::write_file;

namespace {
const char* kGood = R"([units]
system = "solar"
[run]
t_end = 1.0
[nbody]
integrator = "wh"
dt = 0.01
[[bodies]]
name = "Sun"
mass = 1.0
[[bodies]]
name = "Earth"
mass = 3e-6
a = 1.0
e = 0.0
)";
}  // namespace

TEST(Cli, HelpAndVersion) {
  auto r = run_orbita("--help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("run"), std::string::npos);
  EXPECT_NE(r.output.find("render"), std::string::npos);
  r = run_orbita("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("orbita "), std::string::npos) << r.output;
  r = run_orbita("run --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--set"), std::string::npos);
}

TEST(Cli, BadOptionsExitTwo) {
  EXPECT_EQ(run_orbita("").code, 2);                        // no subcommand
  EXPECT_EQ(run_orbita("frobnicate").code, 2);              // unknown subcommand
  EXPECT_EQ(run_orbita("run").code, 2);                     // missing scene
  EXPECT_EQ(run_orbita("run x.toml --threads 0").code, 2);  // out of range
  EXPECT_EQ(run_orbita("run x.toml --bogus").code, 2);
}

TEST(Cli, MissingSceneFileNamesIt) {
  auto r = run_orbita("run /nonexistent/dir/scene.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent/dir/scene.toml"), std::string::npos) << r.output;
}

TEST(Cli, SyntaxErrorNamesFileAndLine) {
  const auto dir = scratch("syntax");
  const auto f = write_file(dir / "broken.toml", "[run]\nt_end = = 1\n");
  auto r = run_orbita("check " + f.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("broken.toml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
}

TEST(Cli, UnknownKeySuggests) {
  const auto dir = scratch("unknown");
  std::string text = kGood;
  text.replace(text.find("t_end"), 5, "t_edn");
  const auto f = write_file(dir / "typo.toml", text);
  auto r = run_orbita("check " + f.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("typo.toml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'run.t_end'"), std::string::npos) << r.output;
  // An optional key misspelt is reported as unknown, with the same suggestion.
  text = kGood;
  text.replace(text.find("[nbody]"), 7, "[nbody]\ncorector = 3");
  const auto g = write_file(dir / "typo2.toml", text);
  r = run_orbita("check " + g.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("typo2.toml:6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'nbody.corrector'"), std::string::npos) << r.output;
}

TEST(Cli, WrongTypeAndRangeNameTheKey) {
  const auto dir = scratch("types");
  const auto f = write_file(dir / "good.toml", kGood);
  auto r = run_orbita("check " + f.string() + " --set nbody.dt=fast");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("nbody.dt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected a number"), std::string::npos) << r.output;
  r = run_orbita("check " + f.string() + " --set run.t_end=-3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("must be > 0"), std::string::npos) << r.output;
  r = run_orbita("check " + f.string() + " --set nbody.integrator=rk4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("nbody.integrator"), std::string::npos) << r.output;
}

TEST(Cli, BadSetAssignment) {
  const auto dir = scratch("set");
  const auto f = write_file(dir / "good.toml", kGood);
  auto r = run_orbita("check " + f.string() + " --set run.t_end");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("expected key=value"), std::string::npos) << r.output;
  r = run_orbita("check " + f.string() + " --set nbody.dtt=0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--set nbody.dtt=0.1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'nbody.dt'"), std::string::npos) << r.output;
}

TEST(Cli, CheckPrintsResolvedScene) {
  const auto dir = scratch("check");
  const auto f = write_file(dir / "good.toml", kGood);
  auto r = run_orbita("check " + f.string() + " --set run.t_end=2.5");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("t_end = 2.5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("snapshot_every"), std::string::npos) << r.output;  // default filled in
}

TEST(Cli, InfoOnBadFileExitsTwo) {
  const auto dir = scratch("info");
  auto r = run_orbita("info " + (dir / "none.h5").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("none.h5"), std::string::npos) << r.output;
  const auto f = write_file(dir / "fake.h5", "not an hdf5 file");
  EXPECT_EQ(run_orbita("info " + f.string()).code, 2);
}

TEST(Cli, EveryShippedSceneChecks) {
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(ORBITA_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".toml") continue;
    auto r = run_orbita("check " + e.path().string());
    EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.output;
  }
}
