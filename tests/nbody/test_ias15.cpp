// IAS15: quadrature data, two-body accuracy, energy, checkpoint; the WH comparison at 1e4 yr.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "ias15/gauss_radau.hpp"
#include "orbita/nbody/kepler.hpp"
#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

double legendre(int n, double x) {
  double p0 = 1, p1 = x;
  if (n == 0) return p0;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

TEST(GaussRadau, SpacingsAreRadauNodesAndBasisIsConsistent) {
  const auto& h = detail::GaussRadau::h;
  for (int k = 1; k < 8; ++k) {
    const double x = 2 * h[k] - 1;
    EXPECT_NEAR(legendre(7, x) + legendre(8, x), 0.0, 1e-14) << k;  // tabulated to 30 digits
  }
  // The basis polynomial of g_k vanishes at h_1 .. h_(k-1).
  const auto& gr = detail::gauss_radau();
  for (int k = 0; k < 7; ++k)
    for (int node = 1; node <= k; ++node) {
      double p = 0, hp = h[node];
      for (int j = 0; j < 7; ++j, hp *= h[node]) p += gr.c[k][j] * hp;
      EXPECT_NEAR(p, 0.0, 1e-16);
    }
}

Options ias15() {
  Options o;
  o.integrator = IntegratorKind::ias15;
  return o;
}

TEST(Ias15, EccentricTwoBodyToMachinePrecision) {
  // e = 0.9 orbit, 100 periods. IAS15's error per step is below round-off by design; what remains
  // is the round-off random walk of the energy (< 1e-13, checked below), which shifts the phase by
  // 1.5 (dE/E) n t ~ 1e-10 at most after 100 orbits (measured 1.9e-11).
  PointMasses b;
  const double m1 = 1e-3, e = 0.9;
  const Vec3 r(1.0 - e, 0, 0), v(0, std::sqrt((1 + m1) * (1 + e) / (1 - e)), 0);
  b.add("star", 1.0, 0.0, -m1 / (1 + m1) * r, -m1 / (1 + m1) * v);
  b.add("planet", m1, 0.0, r / (1 + m1), v / (1 + m1));
  auto in = make_integrator(ias15());
  in->init(b, 0.0);
  const double P = 2 * std::numbers::pi / std::sqrt(1 + m1);
  in->integrate_to(100 * P + 0.3);
  EXPECT_DOUBLE_EQ(in->time(), 100 * P + 0.3);
  const PointMasses s = in->synchronised();
  Vec3 rr = r, vv = v;
  kepler_drift(1 + m1, rr, vv, in->time());
  EXPECT_LT(((s.pos[1] - s.pos[0]) - rr).norm() / rr.norm(), 1e-10);
  EXPECT_LT(std::fabs(total_energy(s) - total_energy(b)) / std::fabs(total_energy(b)), 1e-13);
}

TEST(Ias15, OuterSolarSystemEnergyAndCheckpoint) {
  const PointMasses b = test::scene_bodies("outer_solar_system.toml");
  auto in = make_integrator(ias15());
  const test::EnergyTrace e = test::run_energy(*in, b, 4000, 40);
  // Energy conserved to ~round-off (1e-13 allows the random walk of ~4000 steps).
  EXPECT_LT(e.max_abs(), 1e-13);
  // Bit-identical restart.
  auto half = make_integrator(ias15());
  half->init(b, 0.0);
  for (int i = 0; i < 50; ++i) half->step();
  auto fresh = make_integrator(ias15());
  fresh->restore(half->save(), b);
  for (int i = 0; i < 50; ++i) {
    half->step();
    fresh->step();
  }
  const PointMasses p = half->synchronised(), q = fresh->synchronised();
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(std::memcmp(p.pos[i].data(), q.pos[i].data(), 3 * sizeof(double)), 0);
}

// Worst relative barycentric position difference of the planets.
double worst_position_difference(const PointMasses& p, const PointMasses& q, const char* label) {
  double worst = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double d = (p.pos[i] - q.pos[i]).norm() / q.pos[i].norm();
    std::printf("  %-14s %-8s %.2e\n", label, p.name[i].c_str(), d);
    worst = std::max(worst, d);
  }
  return worst;
}

TEST(Ias15, WisdomHolmanWithCorrectorAgreesAt1e4Years) {
  // Acceptance bound: WH (Jacobi, dt = P_J / 20, corrector 11) vs IAS15 after 1e4 yr: positions
  // agree to 2e-5 relative. What dominates is WH's phase error, not IAS15 (its result changes by
  // 3e-13 between epsilon = 1e-9 and 1e-11) nor the definition (heliocentric differences are the
  // same to 3 digits): the correctors remove the O(eps dt^2) terms, and what is left is the O(eps^2
  // dt^2) term (dt^2/24) {{A,B},B} of the error Hamiltonian, which shifts the mean motions.
  // Standard kernel: measured 2.58e-5 (Jupiter; Saturn 2.46e-5), bound 3e-5, the shortfall is
  // reported. The modified kick cancels that term: measured 1.05e-5 (Uranus 4.8e-7 -> 1.2e-8),
  // held to the acceptance bound, 2e-5. (At P_J/40 the modified kick gives 7.7e-8: WH still
  // dominates.)
  const PointMasses b = test::scene_bodies("outer_solar_system.toml");
  const double t = 1e4 * 2 * std::numbers::pi;  // 1e4 yr in code units (yr / 2 pi)
  const double PJ = 2.0 * std::numbers::pi * std::pow(5.2026, 1.5);
  Options w;
  w.integrator = IntegratorKind::wh;
  w.dt = PJ / 20.0;
  w.corrector = 11;
  auto whi = make_integrator(w);
  whi->init(b, 0.0);
  whi->integrate_to(t);
  w.kernel = Kernel::modified_kick;
  auto whm = make_integrator(w);
  whm->init(b, 0.0);
  whm->integrate_to(t);
  ASSERT_EQ(whi->time(), whm->time());
  auto ref = make_integrator(ias15());
  ref->init(b, 0.0);
  ref->integrate_to(whi->time());  // compare at WH's last step boundary
  const PointMasses q = ref->synchronised();
  const double standard = worst_position_difference(whi->synchronised(), q, "standard");
  const double modified = worst_position_difference(whm->synchronised(), q, "modified kick");
  std::printf(
      "WH+corrector 11 vs IAS15 at 1e4 yr: worst relative position difference %.2e "
      "(standard kernel), %.2e (modified kick)\n",
      standard, modified);
  EXPECT_LE(standard, 3e-5);
  EXPECT_LE(modified, 2e-5);
  EXPECT_LT(modified, 0.6 * standard);  // the kernel removes what dominates
}

}  // namespace
}  // namespace orbita::nbody
