// The per-step state check (find_fault) on hand-made particle sets, and the [run]/[output] keys
// that go with it (max_energy_error, checkpoint_every_wall).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/health_check.hpp"
#include "orbita/sim/run_options.hpp"

namespace orbita::sim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

GasParticles healthy_gas(std::size_t n) {
  GasParticles g;
  g.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.id[i] = 100 + i;
    g.x[i] = static_cast<double>(i);
    g.m[i] = 1.0;
    g.h[i] = 0.5;
    g.rho[i] = 2.0;
    g.u[i] = 1.5;
    g.P[i] = 2.0;
  }
  return g;
}

PointMasses two_bodies() {
  PointMasses b;
  b.add("star", 1.0, 0.0, {0, 0, 0}, {0, 0, 0});
  b.add("planet", 1e-3, 0.0, {1, 0, 0}, {0, 1, 0});
  return b;
}

TEST(HealthCheck, HealthyStateHasNoFault) {
  EXPECT_FALSE(find_fault(healthy_gas(1000), two_bodies()));
  EXPECT_FALSE(find_fault(GasParticles{}, PointMasses{}));
}

TEST(HealthCheck, NamesTheFirstBadGasParticleAndItsField) {
  GasParticles g = healthy_gas(1000);
  g.vy[700] = kNan;
  g.rho[400] = -1.0;
  g.h[900] = 0.0;
  const auto f = find_fault(g, two_bodies());
  ASSERT_TRUE(f);
  EXPECT_FALSE(f->body);
  EXPECT_EQ(f->id, 500u);  // index 400, the lowest bad index
  EXPECT_EQ(f->field, "density");
  EXPECT_EQ(f->describe(), "gas particle 500: density = -1");
}

TEST(HealthCheck, EveryGasFieldIsChecked) {
  struct Case {
    std::vector<double> GasParticles::*field;
    double value;
    const char* name;
  };
  const Case cases[] = {
      {&GasParticles::x, kNan, "position"},         {&GasParticles::z, kInf, "position"},
      {&GasParticles::vx, -kInf, "velocity"},       {&GasParticles::az, kNan, "acceleration"},
      {&GasParticles::u, kNan, "internal energy"},  {&GasParticles::h, -0.1, "smoothing length"},
      {&GasParticles::h, kNan, "smoothing length"}, {&GasParticles::rho, 0.0, "density"},
      {&GasParticles::rho, kInf, "density"}};
  for (const auto& c : cases) {
    GasParticles g = healthy_gas(50);
    (g.*c.field)[7] = c.value;
    const auto f = find_fault(g, {});
    ASSERT_TRUE(f) << c.name;
    EXPECT_EQ(f->id, 107u) << c.name;
    EXPECT_EQ(f->field, c.name);
  }
}

TEST(HealthCheck, NamesABadBody) {
  PointMasses b = two_bodies();
  b.acc[1] = {0, kInf, 0};
  auto f = find_fault(healthy_gas(10), b);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->body);
  EXPECT_EQ(f->field, "acceleration");
  EXPECT_EQ(f->describe(), "body " + std::to_string(b.id[1]) + " (planet): acceleration = inf");
  b = two_bodies();
  b.pos[0].x() = kNan;
  f = find_fault(GasParticles{}, b);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->field, "position");
  EXPECT_EQ(f->name, "star");
}

TEST(RunOptions, WallClockDurations) {
  Config c = Config::parse("[output]\ncheckpoint_every_wall = \"1.5h\"\n[run]\nt_end = 1\n", "s");
  EXPECT_EQ(read_output(c.root(), "s", 1.0).checkpoint_every_wall, 5400.0);
  Section out = c.root().section("output");
  EXPECT_EQ(parse_wall_duration(out, "k", "90s"), 90.0);
  EXPECT_EQ(parse_wall_duration(out, "k", "30min"), 1800.0);
  EXPECT_EQ(parse_wall_duration(out, "k", "off"), 0.0);
  Config d = Config::parse("[run]\nt_end = 1\n", "s");
  EXPECT_EQ(read_output(d.root(), "s", 1.0).checkpoint_every_wall, 0.0);
  EXPECT_EQ(read_run(d.root()).max_energy_error, 0.0);
  // Absent optional keys stay out of the resolved scene (outputs keep their bytes).
  EXPECT_EQ(d.resolved_toml().find("checkpoint_every_wall"), std::string::npos);
  EXPECT_EQ(d.resolved_toml().find("max_energy_error"), std::string::npos);
}

TEST(RunOptions, BadWallClockDurationNamesTheKey) {
  for (const char* bad : {"30", "30 min", "min", "-5s", "0s", "1.5d", ""}) {
    Config c = Config::parse(
        std::string("[run]\nt_end = 1\n[output]\ncheckpoint_every_wall = \"") + bad + "\"\n",
        "scene.toml");
    try {
      read_output(c.root(), "scene", 1.0);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "output.checkpoint_every_wall");
      EXPECT_EQ(e.where(), "scene.toml:4") << e.what();
    }
  }
}

TEST(RunOptions, OutputDirRecordsWhereItWasSet) {
  Config c = Config::parse("[run]\nt_end = 1\n[output]\ndir = \"x/y\"\n", "scene.toml");
  const OutputOptions o = read_output(c.root(), "scene", 1.0);
  EXPECT_EQ(o.dir, "x/y");
  EXPECT_EQ(o.dir_where, "scene.toml:4");
  Config d = Config::parse("[run]\nt_end = 1\nmax_energy_error = 1e-3\n", "scene.toml");
  EXPECT_TRUE(read_output(d.root(), "scene", 1.0).dir_where.empty());
  EXPECT_EQ(read_run(d.root()).max_energy_error, 1e-3);
}

}  // namespace
}  // namespace orbita::sim
