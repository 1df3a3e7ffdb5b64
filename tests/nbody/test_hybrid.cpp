// Hybrid (TRACE-style) integrator: energy through scattering at the default 3 Hill radii, bodies
// outside encounters on the Wisdom-Holman map, time reversibility, checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "hybrid/hybrid.hpp"
#include "orbita/nbody/elements.hpp"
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
      worst = std::max(worst, std::fabs(total_energy(in.synchronised()) - E0) / std::fabs(E0));
    for (const Event& e : in.take_events()) *encounters += e.kind == Event::Kind::encounter_start;
  }
  return worst;
}

TEST(Hybrid, ScatteringConservesEnergyWherePlainWhFails) {
  // Acceptance bound: the scattering scene conserves energy to 1e-8 with the hybrid scheme, at the
  // default switch radius of 3 Hill radii, while plain WH with the same dt loses >= 1e-3. 3000 time
  // units = 480 inner orbits, dozens of encounters.
  Scattering s = scattering_scene();
  ASSERT_EQ(s.opts.encounter_hill_radii, Options{}.encounter_hill_radii);
  ASSERT_EQ(s.opts.encounter_hill_radii, 3.0);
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

// Star, two giant planets, far out a 1e-9 Msun moonlet (Hill radius 0.014 AU) and, optionally, a
// grain orbiting it at 2e-3 AU (0.2 true Hill radii, period 2.8 time units = 5.7 steps): a pair
// in encounter for good.
PointMasses giants(bool with_grain) {
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  const auto add = [&](const char* name, double m, double a, double e, double f) {
    Elements el;
    el.a = a;
    el.e = e;
    el.inc = 0.02 * a;
    el.f = f;
    const StateVector s = elements_to_cartesian(1.0 + m, el);
    b.add(name, m, 0.0, s.r, s.v);
  };
  add("jupiter", 1e-3, 5.2, 0.05, 0.0);
  add("saturn", 3e-4, 9.5, 0.05, 2.0);
  add("moonlet", 1e-9, 14.0, 0.0, 1.0);
  if (with_grain) {
    const double d = 2e-3;
    const Vec3 r = b.pos.back() + d * b.pos.back().normalized();
    const Vec3 v = b.vel.back() + std::sqrt(1e-9 / d) * b.vel.back().normalized();
    b.add("grain", 0.0, 0.0, r, v);
  }
  return b;
}

TEST(Hybrid, BodiesOutsideEncountersStayOnTheWisdomHolmanMap) {
  // Run A: the full system, the moonlet-grain pair in encounter for the whole run. Run B: the same
  // integrator without the (massless) grain, where no flag is ever raised (asserted): the pure WH
  // map, for the same massive system. If the giants and the moonlet stayed on the WH map in run A,
  // their positions agree with run B to round-off (2000 steps, growing ~linearly from 1e-16; the
  // moonlet's IAS15 drift differs from its Kepler drift by ~1e-15 and acts on the giants through
  // its 1e-9 mass): tolerance 1e-11. Had the encounter put them on IAS15 (as a whole-system switch
  // does), they would differ by the WH map's truncation error, measured below against IAS15 and
  // required to be at least 100 times the tolerance, so that the comparison can fail.
  Options o;
  o.integrator = IntegratorKind::hybrid;
  o.dt = 0.5;  // P_Jupiter / 150
  const int steps = 2000;
  auto a = make_integrator(o), b = make_integrator(o);
  auto& ha = dynamic_cast<detail::Hybrid&>(*a);
  auto& hb = dynamic_cast<detail::Hybrid&>(*b);
  a->init(giants(true), 0.0);
  b->init(giants(false), 0.0);
  int flagged_a = 0;
  for (int i = 0; i < steps; ++i) {
    a->step();
    b->step();
    ASSERT_FALSE(hb.last_flags().any()) << "step " << i;
    ASSERT_TRUE(ha.last_flags().peri.empty());
    flagged_a += !ha.last_flags().pairs.empty();
  }
  EXPECT_EQ(flagged_a, steps);
  Options r;
  r.integrator = IntegratorKind::ias15;
  auto ref = make_integrator(r);
  ref->init(giants(false), 0.0);
  ref->integrate_to(b->time());
  const PointMasses pa = a->synchronised(), pb = b->synchronised(), pr = ref->synchronised();
  double map_vs_map = 0.0, map_vs_ias = 0.0;
  for (std::size_t k = 1; k <= 3; ++k) {
    ASSERT_EQ(pa.name[k], pb.name[k]);
    map_vs_map = std::max(map_vs_map, (pa.pos[k] - pb.pos[k]).norm() / pb.pos[k].norm());
    map_vs_ias = std::max(map_vs_ias, (pr.pos[k] - pb.pos[k]).norm() / pb.pos[k].norm());
  }
  const double sep = (pa.pos[4] - pa.pos[3]).norm();
  std::printf(
      "giants: hybrid with/without the encounter %.2e, WH map vs IAS15 %.2e; grain at %.2e\n",
      map_vs_map, map_vs_ias, sep);
  EXPECT_LE(map_vs_map, 1e-11);
  EXPECT_GE(map_vs_ias, 100 * 1e-11);
  EXPECT_NEAR(sep, 2e-3, 1e-3);  // still the moonlet's satellite: its orbit was integrated well
}

// Runs n steps from `start`, reverses the velocities and runs n steps back with options `back`;
// returns the largest position error on return (relative, or absolute below 1 AU).
double return_error(const Options& fwd, const Options& back, const PointMasses& start, int n,
                    int* flagged) {
  auto in = make_integrator(fwd);
  auto& hy = dynamic_cast<detail::Hybrid&>(*in);
  in->init(start, 0.0);
  for (int i = 0; i < n; ++i) {
    in->step();
    *flagged += hy.last_flags().any();
  }
  PointMasses turn = in->synchronised();
  for (auto& v : turn.vel) v = -v;
  auto rev = make_integrator(back);
  rev->init(turn, 0.0);
  for (int i = 0; i < n; ++i) rev->step();
  const PointMasses end = rev->synchronised();
  double err = 0.0;
  for (std::size_t k = 0; k < end.size(); ++k)
    err = std::max(err, (end.pos[k] - start.pos[k]).norm() / std::max(start.pos[k].norm(), 1.0));
  return err;
}

TEST(Hybrid, StepsThroughAnEncounterAreTimeReversible) {
  // TRACE's point: the flags of a step are the union of those found at its two ends, so running
  // back with reversed velocities takes the same flags and retraces the path. 600 steps (24 time
  // units) through the first encounters of the scattering scene and back must return to the start
  // to 1e-11 relative (measured 1e-13): the map and IAS15 are reversible to round-off (~1e-16 per
  // step), amplified by the encounters' exponential divergence. The control run goes back with a
  // different switch radius (3.3 instead of 3 R_H), i.e. other flags on the way back, and must miss
  // by at least 100 times that tolerance: the test can tell a reversible switch from one that is
  // not.
  Scattering s = scattering_scene();
  auto pre = make_integrator(s.opts);
  auto& hy = dynamic_cast<detail::Hybrid&>(*pre);
  pre->init(s.bodies, 0.0);
  while (!hy.in_encounter()) pre->step();  // start at the first encounter
  const PointMasses start = pre->synchronised();
  const int n = 600;
  int flagged = 0, unused = 0;
  const double err = return_error(s.opts, s.opts, start, n, &flagged);
  Options other = s.opts;
  other.encounter_hill_radii = 3.3;
  const double err_other = return_error(s.opts, other, start, n, &unused);
  std::printf("reversibility: %d flagged steps of %d, return error %.2e (other flags back: %.2e)\n",
              flagged, n, err, err_other);
  EXPECT_GT(flagged, 10);
  EXPECT_LE(err, 1e-11);
  EXPECT_GE(err_other, 100 * 1e-11);
}

void expect_same_positions(const PointMasses& p, const PointMasses& q) {
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(std::memcmp(p.pos[i].data(), q.pos[i].data(), 3 * sizeof(double)), 0) << i;
}

TEST(Hybrid, CheckpointRestartIsBitIdentical) {
  // Saved once inside an encounter and once outside; both restarts continue bit for bit.
  Scattering s = scattering_scene();
  for (bool inside : {true, false}) {
    auto half = make_integrator(s.opts);
    auto& hy = dynamic_cast<detail::Hybrid&>(*half);
    half->init(s.bodies, 0.0);
    int n = 0;
    while (hy.in_encounter() != inside || n < 200) {
      half->step();
      ++n;
    }
    auto full = make_integrator(s.opts);
    full->init(s.bodies, 0.0);
    for (int i = 0; i < n + 1500; ++i) full->step();
    auto fresh = make_integrator(s.opts);
    fresh->restore(half->save(), s.bodies);
    for (int i = 0; i < 1500; ++i) fresh->step();
    expect_same_positions(full->synchronised(), fresh->synchronised());
    EXPECT_EQ(full->time(), fresh->time());
  }
}

}  // namespace
}  // namespace orbita::nbody
