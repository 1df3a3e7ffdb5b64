// Hybrid WH/IAS15 integrator: energy through scattering, collisions, ejections, checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

struct Scattering {
  Options opts;
  PointMasses bodies;
};

Scattering scattering_scene() {
  Scattering s;
  s.bodies = test::scene_bodies("close_encounter.toml", &s.opts);
  for (auto& r : s.bodies.radius) r = 0.0;  // no mergers: energy must be conserved
  return s;
}

double max_energy_error(Integrator& in, const PointMasses& b, long steps, int* encounters) {
  in.init(b, 0.0);
  const double E0 = total_energy(b);
  double worst = 0.0;
  for (long s = 1; s <= steps; ++s) {
    in.step();
    if (s % 10 == 0)
      worst = std::max(worst, std::fabs(total_energy(in.synchronized()) - E0) / std::fabs(E0));
    for (const Event& e : in.take_events()) *encounters += e.kind == Event::Kind::encounter_start;
  }
  return worst;
}

TEST(Hybrid, ScatteringConservesEnergyWherePlainWhFails) {
  // The issue: the scattering scene conserves energy to 1e-8 with the hybrid scheme, while plain
  // WH with the same dt loses >= 1e-3. 3000 time units = 480 inner orbits, dozens of encounters.
  Scattering s = scattering_scene();
  const long steps = static_cast<long>(3000.0 / s.opts.dt);
  int enc_hybrid = 0, enc_wh = 0;
  auto hyb = make_integrator(s.opts);
  const double e_hybrid = max_energy_error(*hyb, s.bodies, steps, &enc_hybrid);
  Options plain = s.opts;
  plain.integrator = IntegratorKind::wh;
  auto wh = make_integrator(plain);
  const double e_wh = max_energy_error(*wh, s.bodies, steps, &enc_wh);
  std::printf("scattering: hybrid max|dE/E| %.2e (%d encounters), plain WH %.2e\n", e_hybrid,
              enc_hybrid, e_wh);
  EXPECT_GE(enc_hybrid, 5);
  EXPECT_LE(e_hybrid, 1e-8);
  EXPECT_GE(e_wh, 1e-3);
}

TEST(Hybrid, CollisionMergesConservingMassAndMomentum) {
  PointMasses b;
  b.add("star", 1.0, 0.005, Vec3::Zero(), Vec3::Zero());
  // Two planets heading straight at each other 0.01 apart, radii 1e-3: they touch within a step.
  b.add("p", 1e-3, 1e-3, Vec3(1.0, -0.005, 0), Vec3(0, 1.0, 0));
  b.add("q", 5e-4, 1e-3, Vec3(1.0, 0.005, 0), Vec3(0, -1.0, 0));
  const Vec3 P0 = total_momentum(b);
  Options o;
  o.integrator = IntegratorKind::hybrid;
  o.dt = 0.01;
  auto in = make_integrator(o);
  in->init(b, 0.0);
  bool merged = false;
  for (int i = 0; i < 10; ++i) {
    in->step();
    for (const Event& e : in->take_events())
      if (e.kind == Event::Kind::collision) {
        merged = true;
        EXPECT_EQ(e.description, "q merged into p");
      }
  }
  ASSERT_TRUE(merged);
  const PointMasses s = in->synchronized();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.mass[0] + s.mass[1], 1.0015);
  EXPECT_NEAR(s.radius[1], std::cbrt(2e-9), 1e-15);  // volumes add
  // Momentum: conserved by the merger exactly and by IAS15 to round-off.
  EXPECT_LT((total_momentum(s) - P0).norm(), 1e-15);
}

TEST(Hybrid, EjectedBodyIsRemovedAndReported) {
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  b.add("jupiter", 1e-3, 0.0, Vec3(5, 0, 0), Vec3(0, std::sqrt(1.0 / 5), 0));
  b.add("comet", 0.0, 0.0, Vec3(1, 0, 0), Vec3(0, 2.0, 0));  // v > sqrt(2): unbound
  Options o;
  o.integrator = IntegratorKind::hybrid;
  o.dt = 0.05;
  o.ejection_distance = 50.0;
  auto in = make_integrator(o);
  in->init(b, 0.0);
  bool ejected = false;
  for (int i = 0; i < 1000 && !ejected; ++i) {
    in->step();
    for (const Event& e : in->take_events()) ejected |= e.kind == Event::Kind::ejection;
  }
  ASSERT_TRUE(ejected);
  const PointMasses s = in->synchronized();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.name[1], "jupiter");
}

TEST(Hybrid, CheckpointRestartIsBitIdentical) {
  Scattering s = scattering_scene();
  auto full = make_integrator(s.opts);
  full->init(s.bodies, 0.0);
  auto half = make_integrator(s.opts);
  half->init(s.bodies, 0.0);
  const int n = 4000;  // spans several encounters (both modes are saved at some point)
  for (int i = 0; i < n; ++i) full->step();
  for (int i = 0; i < n / 2; ++i) half->step();
  auto fresh = make_integrator(s.opts);
  fresh->restore(half->save(), s.bodies);
  for (int i = 0; i < n / 2; ++i) fresh->step();
  const PointMasses p = full->synchronized(), q = fresh->synchronized();
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(std::memcmp(p.pos[i].data(), q.pos[i].data(), 3 * sizeof(double)), 0) << i;
}

}  // namespace
}  // namespace orbita::nbody
