// [nbody] options and [[bodies]] reading.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/core/config.hpp"
#include "orbita/nbody/elements.hpp"
#include "orbita/nbody/gravity.hpp"
#include "orbita/nbody/options.hpp"

namespace orbita::nbody {
namespace {

Options opts_of(const std::string& toml) {
  Config c = Config::parse(toml, "scene.toml");
  Options o = parse_options(c.root().section("nbody"));
  c.finish();  // problems are reported together, at the end
  return o;
}

TEST(Options, DefaultsAndChoices) {
  const Options o = opts_of("[nbody]\ndt = 0.1\n");
  EXPECT_EQ(o.integrator, IntegratorKind::wh);
  EXPECT_EQ(o.coordinates, Coordinates::jacobi);
  EXPECT_EQ(o.corrector, 0);
  EXPECT_EQ(o.kernel, Kernel::standard);
  EXPECT_EQ(opts_of("[nbody]\ndt = 0.1\nkernel = \"modified_kick\"\n").kernel,
            Kernel::modified_kick);
  const Options h =
      opts_of("[nbody]\nintegrator = \"hybrid\"\ndt = 0.1\nencounter_hill_radii = 5\n");
  EXPECT_EQ(h.encounter_hill_radii, 5.0);
  EXPECT_EQ(h.coordinates, Coordinates::democratic_heliocentric);   // TRACE's split
  EXPECT_EQ(opts_of("[nbody]\nintegrator = \"ias15\"\n").dt, 0.0);  // adaptive: dt optional
}

TEST(Options, BadValuesAreConfigErrors) {
  EXPECT_THROW(opts_of("[nbody]\n"), ConfigError);  // WH without dt
  EXPECT_THROW(opts_of("[nbody]\ndt = 1\ncorrector = 4\n"), ConfigError);
  EXPECT_THROW(opts_of("[nbody]\ndt = 1\nintegrator = \"rk4\"\n"), ConfigError);
  EXPECT_THROW(opts_of("[nbody]\ndt = 1\nkernel = \"lazy\"\n"), ConfigError);
  EXPECT_THROW(
      opts_of("[nbody]\ndt = 1\ncorrector = 11\ncoordinates = \"democratic_heliocentric\"\n"),
      ConfigError);
  // The hybrid has no correctors and only the democratic heliocentric split.
  EXPECT_THROW(opts_of("[nbody]\nintegrator = \"hybrid\"\ndt = 1\ncorrector = 11\n"), ConfigError);
  EXPECT_THROW(opts_of("[nbody]\nintegrator = \"hybrid\"\ndt = 1\ncoordinates = \"jacobi\"\n"),
               ConfigError);
}

PointMasses bodies_of(const std::string& toml) {
  Config c = Config::parse(toml, "scene.toml");
  PointMasses b = read_bodies(c.root(), Options{});
  c.finish();  // every key was understood
  return b;
}

TEST(ReadBodies, ElementsAreHeliocentricAndResultIsBarycentric) {
  const PointMasses b = bodies_of(R"(
[[bodies]]
name = "Sun"
mass = 1.0
[[bodies]]
name = "Jupiter"
mass = 1e-3
a = 5.2
e = 0.05
inc = 1.3
Omega = 100.5
omega = 14.7
M = 20.0
)");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_LT(total_momentum(b).norm(), 1e-18);
  EXPECT_LT((b.mass[0] * b.pos[0] + b.mass[1] * b.pos[1]).norm(), 1e-15);
  const Elements el = cartesian_to_elements(1.0 + 1e-3, b.pos[1] - b.pos[0], b.vel[1] - b.vel[0]);
  const double deg = M_PI / 180.0;
  EXPECT_NEAR(el.a, 5.2, 1e-12);
  EXPECT_NEAR(el.e, 0.05, 1e-13);
  EXPECT_NEAR(el.inc, 1.3 * deg, 1e-13);
  EXPECT_NEAR(el.Omega, 100.5 * deg, 1e-12);
  EXPECT_NEAR(el.omega, 14.7 * deg, 1e-11);
  EXPECT_NEAR(el.M, 20.0 * deg, 1e-11);
}

TEST(ReadBodies, HeliocentricCartesianAndRadians) {
  const PointMasses b = bodies_of(R"(
[[bodies]]
name = "Star"
mass = 2.0
[[bodies]]
name = "p"
mass = 0.0
frame = "heliocentric"
position = [1.0, 0.0, 0.0]
velocity = [0.0, 1.0, 0.0]
[[bodies]]
name = "q"
mass = 0.0
a = 1.0
f = 1.5707963267948966
angles = "rad"
)");
  EXPECT_NEAR((b.pos[1] - b.pos[0] - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.pos[2] - b.pos[0] - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(b.vel[2].x() - b.vel[0].x(), -std::sqrt(2.0), 1e-15);  // circular, mu = 2
}

TEST(ReadBodies, ErrorsNameTheKey) {
  EXPECT_THROW(bodies_of("[[bodies]]\nname='a'\nmass=1\n[[bodies]]\nname='a'\nmass=0\na=1\n"),
               ConfigError);
  EXPECT_THROW(
      bodies_of(
          "[[bodies]]\nmass=1\n[[bodies]]\nmass=0\na=1\nposition=[1,0,0]\nvelocity=[0,1,0]\n"),
      ConfigError);
  EXPECT_THROW(bodies_of("[[bodies]]\nmass=1\n[[bodies]]\nmass=0\na=1\ne=1.5\n"), ConfigError);
  EXPECT_THROW(bodies_of("[[bodies]]\nmass=0\n"), ConfigError);
  EXPECT_THROW(bodies_of("[[bodies]]\nmass=1\n[[bodies]]\nmass=0\na=1\nM=1\nf=1\n"), ConfigError);
  EXPECT_THROW(bodies_of("[[bodies]]\nmass=1\n[[bodies]]\nmass=0\na=1\nangles='grad'\n"),
               ConfigError);
  try {
    bodies_of("[[bodies]]\nmass=1\n[[bodies]]\nmass=0\nvelocity=[0,1,0]\n");
    FAIL() << "missing position accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orbita::nbody
