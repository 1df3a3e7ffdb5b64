// Sinks: creation by the Bate, Bonnell & Price (1995) criteria and accretion conserving mass,
// linear momentum and angular momentum (orbital + spin) to round-off.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "orbita/sim/sinks.hpp"

namespace {

using orbita::Vec3;
using orbita::sim::BodySet;
using orbita::sph::GasState;

// Random particles in a ball with random velocities (thermal energy through P/rho).
GasState random_gas(std::size_t n, double R, double vscale, std::uint64_t seed) {
  GasState g;
  g.resize(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 x;
    do x = Vec3(u(rng), u(rng), u(rng));
    while (x.norm() > 1.0);
    x *= R;
    g.id[i] = i;
    g.x[i] = x.x(), g.y[i] = x.y(), g.z[i] = x.z();
    g.vx[i] = vscale * u(rng), g.vy[i] = vscale * u(rng), g.vz[i] = vscale * u(rng);
    g.m[i] = 1e-3 * (1.0 + 0.5 * u(rng));
    g.h[i] = 0.05;
    g.rho[i] = 1.0;
    g.P[i] = 1e-6;
    g.divv[i] = -1.0;
  }
  return g;
}

struct Totals {
  double M;
  Vec3 p, L;
};
Totals totals(const GasState& g, const BodySet& s) {
  Totals t{0, Vec3::Zero(), Vec3::Zero()};
  const orbita::PointMasses& b = s.points;
  for (std::size_t k = 0; k < b.size(); ++k) {
    t.M += b.mass[k];
    t.p += b.mass[k] * b.vel[k];
    t.L += b.mass[k] * b.pos[k].cross(b.vel[k]) + s.spin[k];
  }
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 x(g.x[i], g.y[i], g.z[i]), v(g.vx[i], g.vy[i], g.vz[i]);
    t.M += g.m[i];
    t.p += g.m[i] * v;
    t.L += g.m[i] * x.cross(v);
  }
  return t;
}

// Tolerance: each absorbed particle changes the sums by a few operations of relative round-off
// 1.1e-16 on quantities of the size of the totals; 1e-13 relative allows ~1000 accretions.
constexpr double kRoundOff = 1e-13;

TEST(Sinks, AccretionConservesMassMomentumAngularMomentum) {
  GasState g = random_gas(2000, 1.0, 0.05, 7);
  BodySet s;
  s.add(1, 0.5, {0.1, -0.05, 0.02}, {0.01, 0.02, -0.03}, Vec3::Zero(), 0.3);
  s.add(2, 0.3, {-0.4, 0.3, 0.1}, {-0.02, 0.0, 0.01}, Vec3::Zero(), 0.25);
  const Totals before = totals(g, s);
  const std::size_t eaten = orbita::sim::accrete(g, s);
  ASSERT_GT(eaten, 50u);  // bound particles inside the radii are plentiful at these speeds
  const Totals after = totals(g, s);
  EXPECT_EQ(g.size(), 2000u - eaten);
  EXPECT_NEAR(after.M, before.M, kRoundOff * before.M);
  const double pscale = before.M * 0.05, Lscale = before.M * 0.05 * 1.0;
  EXPECT_LT((after.p - before.p).norm(), kRoundOff * pscale);
  EXPECT_LT((after.L - before.L).norm(), kRoundOff * Lscale);
  // The spins carry the orbital angular momentum of the accreted gas about the sinks.
  EXPECT_GT(s.spin[0].norm() + s.spin[1].norm(), 0.0);
}

TEST(Sinks, UnboundParticlesAreNotAccreted) {
  GasState g = random_gas(500, 0.2, 50.0, 3);  // v ~ 50 >> escape speed sqrt(2 M / r) ~ 3
  BodySet s;
  s.add(1, 0.1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.3);
  EXPECT_EQ(orbita::sim::accrete(g, s), 0u);
}

TEST(Sinks, CreationNeedsDensityConvergenceAndBoundGroup) {
  orbita::sim::SinkParams p;
  p.radius = 0.2;
  // A cold, dense, converging clump of 500 particles of total mass ~0.5 inside r = 0.2: bound.
  GasState g = random_gas(500, 0.2, 0.01, 11);
  for (std::size_t i = 0; i < g.size(); ++i) g.rho[i] = 100.0;
  p.rho_threshold = 1000.0;
  BodySet s;
  EXPECT_EQ(orbita::sim::create_sink(g, s, p, 1), "");  // below the threshold
  p.rho_threshold = 10.0;
  for (std::size_t i = 0; i < g.size(); ++i) g.divv[i] = 1.0;
  EXPECT_EQ(orbita::sim::create_sink(g, s, p, 1), "");  // diverging flow
  for (std::size_t i = 0; i < g.size(); ++i) g.P[i] = 100.0 * g.rho[i];
  for (std::size_t i = 0; i < g.size(); ++i) g.divv[i] = -1.0;
  EXPECT_EQ(orbita::sim::create_sink(g, s, p, 1), "");  // too hot: alpha > 1/2
  for (std::size_t i = 0; i < g.size(); ++i) g.P[i] = 1e-6;
  const Totals before = totals(g, s);
  const std::string msg = orbita::sim::create_sink(g, s, p, 1);
  ASSERT_FALSE(msg.empty());
  ASSERT_EQ(s.size(), 1u);
  const Totals after = totals(g, s);
  EXPECT_NEAR(after.M, before.M, kRoundOff * before.M);
  EXPECT_LT((after.p - before.p).norm(), kRoundOff * before.M * 0.01);
  EXPECT_LT((after.L - before.L).norm(), kRoundOff * before.M * 0.01);
  // No second sink within 2 r_acc of the first.
  GasState g2 = random_gas(500, 0.2, 0.01, 12);
  for (std::size_t i = 0; i < g2.size(); ++i) g2.rho[i] = 100.0;
  EXPECT_EQ(orbita::sim::create_sink(g2, s, p, 2), "");
}

}  // namespace
