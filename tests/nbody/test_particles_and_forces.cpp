// Test particles (including the threaded path) and the external-force hook.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "orbita/nbody/elements.hpp"
#include "orbita/nbody/kepler.hpp"
#include "scene_fixture.hpp"
#include "test_particle_ring.hpp"

namespace orbita::nbody {
namespace {

TEST(TestParticles, ManyMasslessBodiesFollowKeplerOrbits) {
  // A star and 3000 test particles (above the 2048 threshold of the threaded loops): with no other
  // mass the Jacobi interaction vanishes, so every particle must follow its Kepler orbit to
  // round-off (1e-11 after 100 steps, as for the two-body test).
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  add_test_particles(b, {3000, 1.0, 0.001, 0.3, 7, 0.01, 11, 0.37});
  for (IntegratorKind kind : {IntegratorKind::wh, IntegratorKind::hybrid}) {
    Options o;
    o.integrator = kind;
    o.dt = 0.05;
    auto in = make_integrator(o);
    in->init(b, 0.0);
    for (int i = 0; i < 100; ++i) in->step();
    const PointMasses s = in->synchronised();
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

TEST(TestParticles, ThreadedJacobiKickMatchesTheGeneralOne) {
  // With many test particles and no external force the Jacobi kick takes each particle's chain
  // (inertial position, attraction of the planets, Jacobi map, Kepler term) in one threaded loop;
  // a zero external force selects the general path. Same operations in the same order except the
  // centre of mass's kick by the round-off sum of the internal forces (~1e-20): agreement to 1e-13
  // relative after 10 steps of planets and 2100 perturbed particles, for both splittings and with
  // a corrector.
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  for (int p = 0; p < 2; ++p) {
    Elements el;
    el.a = 1.0 + 0.7 * p;
    el.e = 0.05;
    el.f = 2.0 * p;
    const StateVector s = elements_to_cartesian(1.0 + 1e-3, el);
    b.add("planet" + std::to_string(p), 1e-3, 0.0, s.r, s.v);
  }
  add_test_particles(b, {2100, 2.5, 0.001, 0.1, 5, 0.01, 7, 0.61});
  for (int variant = 0; variant < 3; ++variant) {
    Options o;
    o.dt = 0.1;
    o.splitting = variant == 1 ? Splitting::kdk : Splitting::dkd;
    o.corrector = variant == 2 ? 11 : 0;
    auto fused = make_integrator(o), general = make_integrator(o);
    general->set_external_force([](const PointMasses& p, std::vector<Vec3>& acc) {
      for (std::size_t i = 0; i < p.size(); ++i) acc[i] = Vec3::Zero();
    });
    fused->init(b, 0.0);
    general->init(b, 0.0);
    for (int i = 0; i < 10; ++i) {
      fused->step();
      general->step();
    }
    const PointMasses p = fused->synchronised(), q = general->synchronised();
    double worst = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      worst = std::max(worst, (p.pos[i] - q.pos[i]).norm() / q.pos[i].norm());
    EXPECT_LT(worst, 1e-13) << fused->name() << " corrector " << o.corrector;
    EXPECT_LT((p.acc[5] - q.acc[5]).norm(), 1e-13 * q.acc[5].norm());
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
      const PointMasses s = in->synchronised();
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
