// Test particles (including the threaded path) and the external-force hook.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/nbody/elements.hpp"
#include "orbita/nbody/kepler.hpp"
#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

TEST(TestParticles, ManyMasslessBodiesFollowKeplerOrbits) {
  // A star and 3000 test particles (above the 2048 threshold of the threaded loops): with no other
  // mass the Jacobi interaction vanishes, so every particle must follow its Kepler orbit to
  // round-off (1e-11 after 100 steps, as for the two-body test).
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  for (int k = 0; k < 3000; ++k) {
    Elements el;
    el.a = 1.0 + 0.001 * k;
    el.e = 0.3 * (k % 7) / 7.0;
    el.inc = 0.01 * (k % 11);
    el.f = 0.37 * k;
    const StateVector s = elements_to_cartesian(1.0, el);
    b.add("tp" + std::to_string(k), 0.0, 0.0, s.r, s.v);
  }
  for (IntegratorKind kind : {IntegratorKind::wh, IntegratorKind::hybrid}) {
    Options o;
    o.integrator = kind;
    o.dt = 0.05;
    auto in = make_integrator(o);
    in->init(b, 0.0);
    for (int i = 0; i < 100; ++i) in->step();
    const PointMasses s = in->synchronized();
    double worst = 0;
    for (std::size_t k = 1; k < b.size(); ++k) {
      Vec3 r = b.pos[k], v = b.vel[k];
      kepler_drift(1.0, r, v, in->time());
      worst = std::max(worst, (s.pos[k] - r).norm() / r.norm());
    }
    EXPECT_LT(worst, 1e-11) << in->name();
    EXPECT_EQ(s.name[2000], "tp1999");  // output keeps the driver's order
  }
}

TEST(ExternalForce, UniformFieldAcceleratesTheCentreOfMass) {
  // A uniform field g on every body moves the centre of mass as g t^2 / 2 and leaves the relative
  // motion alone; every integrator applies it in its kick, exactly for a uniform field.
  const PointMasses b = test::scene_bodies("outer_solar_system.toml");
  const Vec3 g(1e-6, -2e-6, 0.5e-6);
  for (IntegratorKind kind :
       {IntegratorKind::wh, IntegratorKind::leapfrog, IntegratorKind::ias15}) {
    for (Coordinates c : {Coordinates::jacobi, Coordinates::democratic_heliocentric}) {
      if (kind != IntegratorKind::wh && c != Coordinates::jacobi) continue;
      Options o;
      o.integrator = kind;
      o.coordinates = c;
      o.dt = kind == IntegratorKind::leapfrog ? 0.05 : 1.0;
      auto in = make_integrator(o);
      in->set_external_force([&](const PointMasses& p, std::vector<Vec3>& acc) {
        for (std::size_t i = 0; i < p.size(); ++i) acc[i] = g;
      });
      in->init(b, 0.0);
      in->integrate_to(200.0);
      const PointMasses s = in->synchronized();
      Vec3 com = Vec3::Zero();
      double M = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        com += s.mass[i] * s.pos[i];
        M += s.mass[i];
      }
      com /= M;
      const double t = in->time();
      EXPECT_LT((com - 0.5 * t * t * g).norm(), 1e-12 * (0.5 * t * t * g.norm()) + 1e-13)
          << in->name();
    }
  }
}

}  // namespace
}  // namespace orbita::nbody
