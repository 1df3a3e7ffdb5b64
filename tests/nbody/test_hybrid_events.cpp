// Hybrid integrator events: mergers (two planets, a planet and the star), close approaches to the
// star, ejections.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "hybrid/hybrid.hpp"
#include "orbita/nbody/elements.hpp"
#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

Options hybrid_options(double dt) {
  Options o;
  o.integrator = IntegratorKind::hybrid;
  o.dt = dt;
  return o;
}

// Steps until an event of `kind` (at most max_steps); returns its description ("" if none).
std::string run_until(Integrator& in, Event::Kind kind, int max_steps) {
  for (int i = 0; i < max_steps; ++i) {
    in.step();
    for (const Event& e : in.take_events())
      if (e.kind == kind) return e.description;
  }
  return "";
}

TEST(HybridEvents, PlanetsMergeConservingMassAndMomentum) {
  PointMasses b;
  b.add("star", 1.0, 0.005, Vec3::Zero(), Vec3::Zero());
  // Two planets heading straight at each other 0.01 apart, radii 1e-3: they touch within a step,
  // inside the IAS15 drift of the flagged pair.
  b.add("p", 1e-3, 1e-3, Vec3(1.0, -0.005, 0), Vec3(0, 1.0, 0));
  b.add("q", 5e-4, 1e-3, Vec3(1.0, 0.005, 0), Vec3(0, -1.0, 0));
  const Vec3 P0 = total_momentum(b);
  auto in = make_integrator(hybrid_options(0.01));
  in->init(b, 0.0);
  EXPECT_EQ(run_until(*in, Event::Kind::collision, 10), "q merged into p");
  const PointMasses s = in->synchronised();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.mass[0] + s.mass[1], 1.0015);
  EXPECT_NEAR(s.radius[1], std::cbrt(2e-9), 1e-15);  // volumes add
  // Momentum: the merger conserves it exactly, the kicks (pairwise) and IAS15 to round-off of the
  // unit-size velocities (the split's Kepler parts exchange momentum with the star only through
  // the jump, exactly).
  EXPECT_LT((total_momentum(s) - P0).norm(), 1e-15);
  // A checkpoint after the merger restores from the driver's original bodies (the survivor keeps
  // its new mass and radius) and continues bit for bit.
  auto fresh = make_integrator(hybrid_options(0.01));
  fresh->restore(in->save(), b);
  for (int i = 0; i < 50; ++i) {
    in->step();
    fresh->step();
  }
  const PointMasses p = in->synchronised(), q = fresh->synchronised();
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.mass[1], p.mass[1]);
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_EQ(std::memcmp(p.pos[k].data(), q.pos[k].data(), 3 * sizeof(double)), 0) << k;
}

TEST(HybridEvents, PlanetFallingIntoTheStarMerges) {
  // A planet dropped from 1 AU with 1 % of the circular speed falls almost radially: its pericentre
  // (3e-4 AU) is inside the star (radius 0.005 AU), so the close-approach flag puts the step on
  // IAS15, which sees the contact; the star absorbs it conserving mass and momentum.
  PointMasses b;
  b.add("star", 1.0, 0.005, Vec3::Zero(), Vec3::Zero());
  b.add("jupiter", 1e-3, 0.0, Vec3(5.2, 0, 0), Vec3(0, std::sqrt(1.0 / 5.2), 0));
  b.add("doomed", 1e-5, 1e-4, Vec3(0, 1.0, 0), Vec3(0.01, 0, 0));
  const Vec3 P0 = total_momentum(b);
  auto in = make_integrator(hybrid_options(0.02));
  in->init(b, 0.0);
  EXPECT_EQ(run_until(*in, Event::Kind::collision, 2000), "doomed merged into star");
  const PointMasses s = in->synchronised();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.mass[0], 1.00001);
  EXPECT_LT((total_momentum(s) - P0).norm(), 1e-15);
}

TEST(HybridEvents, CloseApproachToTheStarIsIntegratedAccurately) {
  // A Neptune-mass comet with pericentre q = 0.05 AU (e = 0.99) and a Jupiter: with dt = 0.05 the
  // pericentre passage (time scale sqrt(q^3 / G M) = 0.011) is shorter than a step, so plain WH
  // is badly wrong there. The hybrid flags the comet (q < r_peri = (G M)^(1/3) (10 dt)^(2/3) =
  // 0.63 AU) and takes those steps with IAS15. After one pericentre passage the energy is conserved
  // to 1e-9 (the WH map's own error on the rest of the orbit, dt = P_J / 1400), plain WH's error
  // is >= 1e-4.
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  b.add("jupiter", 1e-3, 0.0, Vec3(5.2, 0, 0), Vec3(0, std::sqrt(1.0 / 5.2), 0));
  Elements el;
  el.a = 5.0;
  el.e = 0.99;
  el.inc = 0.3;
  el.M = -0.05;  // a little before pericentre (M advances 0.018 per time unit)
  const StateVector c = elements_to_cartesian(1.0 + 5e-5, el);
  b.add("comet", 5e-5, 0.0, c.r, c.v);
  const double t_end = 30.0;
  const double E0 = total_energy(b);
  Options o = hybrid_options(0.05);
  auto in = make_integrator(o);
  auto& hy = dynamic_cast<detail::Hybrid&>(*in);
  in->init(b, 0.0);
  int peri_steps = 0;
  while (in->time() < t_end - 0.5 * o.dt) {
    in->step();
    peri_steps += !hy.last_flags().peri.empty();
  }
  const double e_hybrid = std::fabs(total_energy(in->synchronised()) - E0) / std::fabs(E0);
  o.integrator = IntegratorKind::wh;
  o.coordinates = Coordinates::democratic_heliocentric;
  auto wh = make_integrator(o);
  wh->init(b, 0.0);
  wh->integrate_to(t_end);
  const double e_wh = std::fabs(total_energy(wh->synchronised()) - E0) / std::fabs(E0);
  std::printf("pericentre passage: %d full-IAS15 steps, |dE/E| hybrid %.2e, plain WH %.2e\n",
              peri_steps, e_hybrid, e_wh);
  EXPECT_GT(peri_steps, 0);
  EXPECT_LT(peri_steps, 200);  // only near pericentre (0.63 AU): the rest stays on the map
  EXPECT_LE(e_hybrid, 1e-9);
  EXPECT_GE(e_wh, 1e-4);
}

TEST(HybridEvents, EjectedBodyIsRemovedAndReported) {
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  b.add("jupiter", 1e-3, 0.0, Vec3(5, 0, 0), Vec3(0, std::sqrt(1.0 / 5), 0));
  b.add("comet", 0.0, 0.0, Vec3(1, 0, 0), Vec3(0, 2.0, 0));  // v > sqrt(2): unbound
  Options o = hybrid_options(0.05);
  o.ejection_distance = 50.0;
  auto in = make_integrator(o);
  in->init(b, 0.0);
  EXPECT_EQ(run_until(*in, Event::Kind::ejection, 1000).rfind("comet ejected (r = ", 0), 0u);
  const PointMasses s = in->synchronised();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.name[1], "jupiter");
}

TEST(HybridEvents, CorrectorIsRejected) {
  Options o = hybrid_options(0.05);
  o.corrector = 11;
  EXPECT_THROW(make_integrator(o), ConfigError);
}

}  // namespace
}  // namespace orbita::nbody
