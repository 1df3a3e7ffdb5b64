// Two disc galaxies on a parabolic orbit: the pericentre of their centres' Kepler orbit, ids.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "orbita/galaxy/frame.hpp"
#include "orbita/galaxy/merger.hpp"

namespace orbita::galaxy {
namespace {

TEST(Merger, ParabolicOrbitHasTheAskedPericentre) {
  for (double r0 : {10.0, 30.0, 100.0, 1000.0}) {
    const RelativeOrbit o = parabolic_orbit(3.0, 10.0, r0);
    EXPECT_NEAR(o.x.norm(), r0, 1e-12 * r0);
    EXPECT_NEAR(o.v.squaredNorm(), 2 * 3.0 / r0, 1e-12 / r0);  // parabolic: E = 0
    EXPECT_NEAR(kepler_pericentre(3.0, o.x, o.v), 10.0, 1e-10);
    EXPECT_LE(o.x.dot(o.v), 0.0);  // approaching
  }
}

// Centre of mass of the particles [begin, end) of each type, with the counts of galaxy 1 first.
struct Range {
  std::size_t gas, dm, stars;
};
Moments part(const sph::InitialConditions& ic, Range lo, Range hi) {
  double m = 0;
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  const auto add = [&](const auto& p, std::size_t a, std::size_t b) {
    for (std::size_t i = a; i < b; ++i) {
      m += p.m[i];
      x += p.m[i] * Vec3(p.x[i], p.y[i], p.z[i]);
      v += p.m[i] * Vec3(p.vx[i], p.vy[i], p.vz[i]);
    }
  };
  add(ic.gas, lo.gas, hi.gas);
  add(ic.dark_matter, lo.dm, hi.dm);
  add(ic.stars, lo.stars, hi.stars);
  return {m, x / m, v / m};
}

TEST(Merger, CentresOrbitWithTheAskedPericentreAndIdsAreUnique) {
  // The Kepler pericentre of the two galaxies' centres of mass (from their particles, M = M1 +
  // M2 of the particles) equals the key to 1e-6 (relative; rounding only).
  MergerParams p;
  p.galaxy.n_particles = 30000;
  p.mass_ratio = 0.5;
  p.pericentre = 12.0;
  p.separation = 80.0;
  p.inclination_1 = 30 * std::numbers::pi / 180, p.omega_1 = 60 * std::numbers::pi / 180;
  p.inclination_2 = -50 * std::numbers::pi / 180, p.omega_2 = 10 * std::numbers::pi / 180;
  sph::SphOptions o;
  const GalaxySetup g = make_merger(p, o);
  DiscGalaxyParams p1 = p.galaxy, p2 = scaled_galaxy(p.galaxy, p.mass_ratio);
  p1.n_particles = 20000, p2.n_particles = 10000;  // 3e4 split 1 : 0.5
  const ParticleSplit a = split_particles(p1), b = split_particles(p2);
  const Range r0{0, 0, 0}, r1{a.gas, a.halo, a.disc + a.bulge},
      r2{a.gas + b.gas, a.halo + b.halo, a.disc + a.bulge + b.disc + b.bulge};
  ASSERT_EQ(g.ic.gas.size(), r2.gas);
  ASSERT_EQ(g.ic.dark_matter.size(), r2.dm);
  ASSERT_EQ(g.ic.stars.size(), r2.stars);
  const Moments c1 = part(g.ic, r0, r1), c2 = part(g.ic, r1, r2), all = moments(g.ic);
  const double q =
      kepler_pericentre(c1.mass + c2.mass, c2.centre - c1.centre, c2.velocity - c1.velocity);
  std::printf("  M1 = %.4f, M2 = %.4f, separation %.6f, pericentre %.9f\n", c1.mass, c2.mass,
              (c2.centre - c1.centre).norm(), q);
  EXPECT_NEAR(q / p.pericentre, 1.0, 1e-6);
  EXPECT_NEAR((c2.centre - c1.centre).norm() / p.separation, 1.0, 1e-6);
  EXPECT_LT(all.centre.norm(), 1e-10);
  EXPECT_LT(all.velocity.norm(), 1e-12);
  std::set<std::uint64_t> ids(g.ic.gas.id.begin(), g.ic.gas.id.end());
  ids.insert(g.ic.dark_matter.id.begin(), g.ic.dark_matter.id.end());
  ids.insert(g.ic.stars.id.begin(), g.ic.stars.id.end());
  EXPECT_EQ(ids.size(), 30000u);
  // Galaxy 1's disc spin (its disc stars' angular momentum about its centre) is the rotated z.
  Vec3 L = Vec3::Zero();
  for (std::size_t i = 0; i < a.disc; ++i) {
    const auto& s = g.ic.stars;
    L += s.m[i] * (Vec3(s.x[i], s.y[i], s.z[i]) - c1.centre)
                      .cross(Vec3(s.vx[i], s.vy[i], s.vz[i]) - c1.velocity);
  }
  const Vec3 want = disc_orientation(p.inclination_1, p.omega_1) * Vec3::UnitZ();
  EXPECT_GT(L.normalized().dot(want), 0.999);
}

}  // namespace
}  // namespace orbita::galaxy
