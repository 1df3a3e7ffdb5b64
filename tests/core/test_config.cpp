// Scene configuration: typed reads, defaults, overrides, and every error path.
#include <gtest/gtest.h>

#include "orbita/core/config.hpp"

using orbita::Bounds;
using orbita::Config;
using orbita::ConfigError;
using orbita::FileError;

namespace {

const char* kScene = R"(
title = "test"
[run]
t_end = 10.0
max_steps = 100
[nbody]
integrator = "wh"
dt = 0.5
[[bodies]]
name = "Sun"
mass = 1
position = [0, 0, 0]
[[bodies]]
name = "Earth"
mass = 3e-6
)";

// Runs `f` and returns the ConfigError message it throws (fails the test if none).
template <class F>
std::string config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return {};
}

}  // namespace

TEST(Config, ReadsTypedValuesAndDefaults) {
  Config c = Config::parse(kScene, "scene.toml");
  auto root = c.root();
  EXPECT_EQ(root.string("title"), "test");
  auto run = root.section("run");
  EXPECT_DOUBLE_EQ(run.number("t_end", Bounds::positive()), 10.0);
  EXPECT_EQ(run.integer("max_steps", 0), 100);
  EXPECT_DOUBLE_EQ(root.section("output").number("snapshot_every", 0.25), 0.25);
  auto bodies = root.array_of_tables("bodies");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_DOUBLE_EQ(bodies[1].number("mass"), 3e-6);  // integer 1 and float both accepted
  EXPECT_DOUBLE_EQ(bodies[0].number("mass"), 1.0);
  EXPECT_EQ(bodies[0].vec3("position"), orbita::Vec3::Zero());
  EXPECT_EQ(bodies[1].vec3("position", orbita::Vec3(1, 2, 3)), orbita::Vec3(1, 2, 3));
  for (auto& b : bodies) b.string("name");
  root.section("nbody").string("integrator");
  root.section("nbody").number("dt");
  EXPECT_NO_THROW(c.finish());
}

TEST(Config, UnknownKeyNamesFileLineAndSuggests) {
  Config c = Config::parse("[run]\nt_edn = 3\n", "scene.toml");
  c.root().section("run").number("t_end", 1.0);
  const std::string msg = config_error([&] { c.finish(); });
  EXPECT_NE(msg.find("scene.toml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("run.t_edn"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'run.t_end'"), std::string::npos) << msg;
}

TEST(Config, UnknownTableAndKeyInArrayOfTables) {
  Config c = Config::parse("[[bodies]]\nmas = 1\n[nbdy]\ndt = 1\n", "s.toml");
  for (auto& b : c.root().array_of_tables("bodies")) b.number("mass", 0.0);
  c.root().section("nbody").number("dt", 1.0);
  const auto unknown = c.unknown_keys();
  ASSERT_EQ(unknown.size(), 2u);
  std::string all = unknown[0] + "\n" + unknown[1];
  EXPECT_NE(all.find("bodies[0].mas"), std::string::npos) << all;
  EXPECT_NE(all.find("did you mean 'bodies[].mass'"), std::string::npos) << all;
  EXPECT_NE(all.find("did you mean 'nbody'"), std::string::npos) << all;
}

TEST(Config, KeyInWrongTableSuggestsTheRightOne) {
  Config c = Config::parse("[run]\nt_end = 1\ndt = 1\n", "s.toml");
  c.root().section("run").number("t_end");
  c.root().section("nbody").number("dt", 1.0);
  const std::string msg = config_error([&] { c.finish(); });
  EXPECT_NE(msg.find("did you mean 'nbody.dt'"), std::string::npos) << msg;
}

TEST(Config, WrongTypeIsAnError) {
  Config c = Config::parse("[run]\nt_end = \"ten\"\n", "s.toml");
  const std::string msg = config_error([&] {
    c.root().section("run").number("t_end");
    c.finish();
  });
  EXPECT_NE(msg.find("s.toml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;
}

TEST(Config, IntegerRejectsFloat) {
  Config c = Config::parse("[run]\nmax_steps = 1.5\n", "s.toml");
  const std::string msg = config_error([&] {
    c.root().section("run").integer("max_steps", 0);
    c.finish();
  });
  EXPECT_NE(msg.find("expected an integer"), std::string::npos) << msg;
}

TEST(Config, OutOfRangeIsAnError) {
  Config c = Config::parse("[run]\nt_end = -1\n", "s.toml");
  const std::string msg = config_error([&] {
    c.root().section("run").number("t_end", Bounds::positive());
    c.finish();
  });
  EXPECT_NE(msg.find("must be > 0"), std::string::npos) << msg;
}

TEST(Config, MissingRequiredKey) {
  Config c = Config::parse("[run]\n", "s.toml");
  const std::string msg = config_error([&] {
    c.root().section("run").number("t_end");
    c.finish();
  });
  EXPECT_NE(msg.find("run.t_end"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(Config, ChoiceValidatesAndSuggests) {
  enum class K { wh, ias15 };
  Config c = Config::parse("[nbody]\nintegrator = \"ias51\"\n", "s.toml");
  const std::string msg = config_error([&] {
    c.root().section("nbody").choice<K>("integrator", "wh", {{"wh", K::wh}, {"ias15", K::ias15}});
    c.finish();
  });
  EXPECT_NE(msg.find("did you mean \"ias15\""), std::string::npos) << msg;
}

TEST(Config, BadReadsGiveTheDefaultAndEveryProblemIsReportedTogether) {
  Config c = Config::parse(
      "[run]\nt_end = \"ten\"\nmax_steps = 1.5\n[nbody]\nd_t = 0.01\nkind = \"ias51\"\n", "s.toml");
  enum class K { wh, ias15 };
  auto run = c.root().section("run");
  EXPECT_DOUBLE_EQ(run.number("t_end", Bounds::positive()), 1.0);  // a placeholder in range
  EXPECT_EQ(run.integer("max_steps", 7), 7);                       // the default
  auto nbody = c.root().section("nbody");
  EXPECT_EQ(nbody.choice<K>("kind", "wh", {{"wh", K::wh}, {"ias15", K::ias15}}), K::wh);
  EXPECT_DOUBLE_EQ(nbody.number("dt", 0.0), 0.0);
  nbody.report("dt", "a fixed-step integrator needs dt > 0");  // a component's own check
  EXPECT_TRUE(c.has_problems());
  EXPECT_TRUE(nbody.has_problems());
  try {
    c.finish();
    FAIL() << "expected ConfigErrors";
  } catch (const orbita::ConfigErrors& e) {
    const std::string msg = e.what();
    ASSERT_EQ(e.problems().size(), 5u) << msg;
    EXPECT_NE(msg.find("5 problems in s.toml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("s.toml:2: key 'run.t_end': expected a number"), std::string::npos) << msg;
    EXPECT_NE(msg.find("s.toml:3: key 'run.max_steps': expected an integer"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("key 'nbody.kind': unknown choice \"ias51\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("key 'nbody.dt': a fixed-step integrator needs dt > 0"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("s.toml:5: key 'nbody.d_t': unknown key; did you mean 'nbody.dt'?"),
              std::string::npos)
        << msg;
    EXPECT_EQ(e.key(), "run.t_end");  // as a ConfigError: the first problem
  }
}

TEST(Config, OneProblemPerKeyAndAnEarlyStopNamesOnlyLikelyTypos) {
  Config c = Config::parse("[a]\nx = \"s\"\ny = 2\ncooling_law = 1\nx_ = 3\n", "s.toml");
  auto a = c.root().section("a");
  a.number("x", 0.0);
  a.report("x", "a second reason for the same key is not shown");
  try {
    a.fail("y", "reading cannot go on");
  } catch (const ConfigError&) {
  }
  try {
    c.finish(false);
    FAIL() << "expected ConfigErrors";
  } catch (const orbita::ConfigErrors& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find("second reason"), std::string::npos) << msg;
    EXPECT_NE(msg.find("key 'a.y': reading cannot go on"), std::string::npos) << msg;
    EXPECT_NE(msg.find("key 'a.x_': unknown key; did you mean 'a.x'?"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("a.cooling_law"), std::string::npos) << msg;  // maybe valid: never asked for
    EXPECT_NE(msg.find("keys after it were not checked"), std::string::npos) << msg;
  }
}

TEST(Config, OverridesReplaceAndAddKeys) {
  Config c = Config::parse(kScene, "s.toml");
  c.set("run.t_end=20");
  c.set("nbody.dt=0.01");
  c.set("nbody.integrator=ias15");  // bare word -> string
  c.set("bodies.1.mass=1e-3");
  c.set("output.dir=\"out/x\"");
  auto root = c.root();
  EXPECT_DOUBLE_EQ(root.section("run").number("t_end"), 20.0);
  EXPECT_DOUBLE_EQ(root.section("nbody").number("dt"), 0.01);
  EXPECT_EQ(root.section("nbody").string("integrator"), "ias15");
  EXPECT_DOUBLE_EQ(root.array_of_tables("bodies")[1].number("mass"), 1e-3);
  EXPECT_EQ(root.section("output").string("dir"), "out/x");
}

// "key=" removes the key: the default is read, and a key the scene would refuse is gone.
TEST(Config, EmptyOverrideRemovesTheKey) {
  Config c = Config::parse(kScene, "s.toml");
  c.set("run.t_end=");
  c.set("nbody.no_such_key=");  // absent: nothing happens
  c.set("missing_table.key=");  // no table is made for it
  c.set("output.dir=\"\"");     // an empty string is written as a TOML literal
  auto root = c.root();
  EXPECT_FALSE(root.section("run").has("t_end"));
  EXPECT_DOUBLE_EQ(root.section("run").number("t_end", 7.0), 7.0);
  EXPECT_FALSE(root.has("missing_table"));
  EXPECT_EQ(root.section("output").string("dir"), "");
}

TEST(Config, BadOverridesAreErrors) {
  Config c = Config::parse(kScene, "s.toml");
  EXPECT_THROW(c.set("no_equals_sign"), ConfigError);
  EXPECT_THROW(c.set("=3"), ConfigError);
  EXPECT_THROW(c.set("run..t_end=3"), ConfigError);
  EXPECT_THROW(c.set("bodies.7.mass=1"), ConfigError);  // index out of range
  EXPECT_THROW(c.set("run.t_end.x=1"), ConfigError);    // t_end is a value, not a table
  // A wrong-typed override is reported against --set when read.
  c.set("run.t_end=abc");
  const std::string msg = config_error([&] {
    c.root().section("run").number("t_end");
    c.finish();
  });
  EXPECT_NE(msg.find("--set run.t_end=abc"), std::string::npos) << msg;
}

TEST(Config, OverrideOfUnknownKeyIsReported) {
  Config c = Config::parse(kScene, "s.toml");
  c.set("run.t_endd=5");
  auto root = c.root();
  root.section("run").number("t_end");
  root.section("run").integer("max_steps");
  root.string("title");
  root.section("nbody").string("integrator");
  root.section("nbody").number("dt");
  for (auto& b : root.array_of_tables("bodies")) {
    b.string("name");
    b.number("mass");
    b.vec3("position", orbita::Vec3::Zero());
  }
  const std::string msg = config_error([&] { c.finish(); });
  EXPECT_NE(msg.find("--set run.t_endd=5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'run.t_end'"), std::string::npos) << msg;
}

TEST(Config, MissingFileAndSyntaxError) {
  EXPECT_THROW(Config::load("/nonexistent/scene.toml"), FileError);
  try {
    Config::parse("[run]\nt_end = = 3\n", "broken.toml");
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.toml"), std::string::npos) << e.what();
  }
}

TEST(Config, ResolvedTomlHasDefaultsAndParsesBack) {
  Config c = Config::parse(kScene, "s.toml");
  c.set("run.t_end=7");
  auto root = c.root();
  root.section("run").number("t_end");
  root.section("output").number("snapshot_every", 0.5);
  for (auto& b : root.array_of_tables("bodies")) b.number("mass");
  const std::string text = c.resolved_toml();
  Config back = Config::parse(text, "resolved");
  EXPECT_DOUBLE_EQ(back.root().section("run").number("t_end"), 7.0);
  EXPECT_DOUBLE_EQ(back.root().section("output").number("snapshot_every"), 0.5);
  EXPECT_DOUBLE_EQ(back.root().array_of_tables("bodies")[1].number("mass"), 3e-6);
  EXPECT_EQ(c.resolved_flat().front().first, "run.t_end");
}

TEST(Config, EditDistanceCountsTranspositionsOnce) {
  EXPECT_EQ(orbita::edit_distance("t_end", "t_edn"), 1u);
  EXPECT_EQ(orbita::edit_distance("kitten", "sitting"), 3u);
  EXPECT_FALSE(orbita::closest_match("zzzzzz", {"t_end", "dt"}).has_value());
}
