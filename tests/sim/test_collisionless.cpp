// Collisionless particles in the gas driver: leapfrog with global and individual steps on orbits
// of known solution, momentum conservation with gas, and bit-identical checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "orbita/gravity/mass_model.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sim {
namespace {

void add(CollisionlessParticles& p, std::uint64_t id, double m, double eps, const Vec3& x,
         const Vec3& v) {
  p.resize(p.size() + 1);
  const std::size_t i = p.size() - 1;
  p.id[i] = id, p.m[i] = m, p.eps[i] = eps;
  p.x[i] = x[0], p.y[i] = x[1], p.z[i] = x[2];
  p.vx[i] = v[0], p.vy[i] = v[1], p.vz[i] = v[2];
}

GasPhysics gravity_physics(bool individual, GravityMethod method = GravityMethod::direct) {
  GasPhysics physics;
  physics.sph.integrator.individual_timesteps = individual;
  GravityOptions g;
  g.enabled = true;
  g.method = method;
  physics.gravity = g;
  return physics;
}

Vec3 position(const CollisionlessParticles& p, std::size_t i) {
  return {p.x[i], p.y[i], p.z[i]};
}

// A light star on a circular orbit of radius 2 in a Hernquist potential (M = 1, a = 1) beside a
// second light star far out: both orbits are circles to the accuracy of the leapfrog.
class HernquistOrbit : public ::testing::TestWithParam<bool> {};

TEST_P(HernquistOrbit, CircularOrbitStaysCircularAndConservesEnergy) {
  GasPhysics physics = gravity_physics(GetParam());
  physics.gravity->step_accuracy = 0.0025;
  const gravity::HernquistModel halo{1.0, 1.0};
  physics.external.parts = {halo};
  sph::InitialConditions ic;
  for (const double R : {2.0, 8.0}) {
    const double vc = gravity::circular_velocity(halo, R);
    add(ic.stars, static_cast<std::uint64_t>(R), 1e-12, 1e-2, {R, 0, 0}, {0, vc, 0});
  }
  GasSystem sys(physics, std::move(ic));
  const double E0 = sys.conserved().total();
  const double period = 2 * std::numbers::pi * 2.0 / gravity::circular_velocity(halo, 2.0);
  double worst = 0;
  for (int k = 1; k <= 5; ++k) {
    sys.run_to(k * period);
    const CollisionlessParticles& p = sys.collisionless().p;
    worst = std::max(worst, std::abs(position(p, 0).norm() - 2.0) / 2.0);
    worst = std::max(worst, std::abs(position(p, 1).norm() - 8.0) / 8.0);
  }
  // Leapfrog on a circular orbit: the radius oscillates by O(dt^2); with eta = 0.0025 and
  // eps = 0.01 the inner step is ~1/1300 of its period (measured after five periods: radius
  // to 7e-6, energy to 4e-11, phase error 2e-4 rad).
  EXPECT_LT(worst, 5e-5);
  EXPECT_NEAR(sys.conserved().total() / E0, 1.0, 1e-9);
  const CollisionlessParticles& p = sys.collisionless().p;
  EXPECT_NEAR(p.x[0], 2.0, 1e-4);
  EXPECT_NEAR(p.y[0], 0.0, 2e-3);
  if (GetParam()) {
    // Individual steps: the outer star (16x smaller acceleration) is on a longer step.
    EXPECT_GT(sys.collisionless().dt_stable[1], 2 * sys.collisionless().dt_stable[0]);
  }
}

INSTANTIATE_TEST_SUITE_P(Steps, HernquistOrbit, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Individual" : "Global"; });

TEST(Collisionless, TwoBodyKeplerOrbitHasItsPeriod) {
  // Two equal dark matter particles (m = 0.5 each, G M = 1) on an orbit of a = 1, e = 0.5,
  // softening far inside pericentre: the separation after one period T = 2 pi returns to its
  // start, and the energy stays within the leapfrog's bound.
  for (const bool individual : {false, true}) {
    GasPhysics physics = gravity_physics(individual);
    physics.gravity->step_accuracy = 0.002;
    sph::InitialConditions ic;
    const double e = 0.5, rp = 1 - e, vp = std::sqrt((1 + e) / (1 - e));
    add(ic.dark_matter, 1, 0.5, 1e-3, {-rp / 2, 0, 0}, {0, -vp / 2, 0});
    add(ic.dark_matter, 2, 0.5, 1e-3, {rp / 2, 0, 0}, {0, vp / 2, 0});
    GasSystem sys(physics, std::move(ic));
    const double E0 = sys.conserved().total();
    EXPECT_NEAR(E0, -0.5 * 0.5 / 2.0, 1e-9);  // -G m1 m2 / (2a)
    sys.run_to(2 * std::numbers::pi);
    const CollisionlessParticles& p = sys.collisionless().p;
    const Vec3 d = position(p, 1) - position(p, 0);
    // Measured: 5e-9 and 1.2e-4 (the leapfrog's phase error), energy 1.5e-8.
    EXPECT_NEAR(d[0], rp, 1e-6) << (individual ? "individual" : "global");
    EXPECT_NEAR(d[1], 0.0, 1e-3) << (individual ? "individual" : "global");
    EXPECT_NEAR(sys.conserved().total() / E0, 1.0, 1e-7);
  }
}

sph::InitialConditions gas_and_halo() {
  sph::SphOptions o;
  sph::UniformParams u;
  u.n_particles = 512;
  u.box = sph::Box{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {false, false, false}};
  u.u = 0.05;
  sph::InitialConditions ic = sph::uniform_setup(u, o);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-1.0, 1.0), v(-0.2, 0.2);
  for (std::uint64_t k = 0; k < 300; ++k) {
    auto& set = k % 3 ? ic.dark_matter : ic.stars;
    add(set, 1000 + k, 1.0 / 300, 0.05, {x(rng), x(rng), x(rng)}, {v(rng), v(rng), v(rng)});
  }
  return ic;
}

TEST(Collisionless, GasAndCollisionlessConserveMomentumWithDirectGravity) {
  // Direct summation is pairwise symmetric: with global steps the total momentum of gas + dark
  // matter + stars stays at its start to round-off (1e-12 of the scale sum m |v|). (Individual
  // steps kick the two members of a pair over different lengths, which breaks the symmetry.)
  GasPhysics physics = gravity_physics(false);
  physics.sph.eos.gamma = 5.0 / 3.0;
  GasSystem sys(physics, gas_and_halo());
  const Conserved c0 = sys.conserved();
  double scale = 0;
  for (std::size_t i = 0; i < sys.collisionless().size(); ++i)
    scale += sys.collisionless().p.m[i] * 0.2;
  for (int k = 0; k < 20; ++k) sys.step(1e9);
  const Conserved c1 = sys.conserved();
  EXPECT_LT((c1.momentum - c0.momentum).norm(), 1e-12 * scale);
  EXPECT_NEAR(c1.mass, c0.mass, 1e-14);
  EXPECT_EQ(sys.collisionless().of(CollisionlessType::stars).size(), 100u);
  EXPECT_EQ(sys.collisionless().of(CollisionlessType::dark_matter).size(), 200u);
}

TEST(Collisionless, CheckpointContinuesBitIdentically) {
  GasPhysics physics = gravity_physics(true, GravityMethod::tree);
  physics.sph.eos.gamma = 5.0 / 3.0;
  GasSystem a(physics, gas_and_halo());
  for (int k = 0; k < 3; ++k) a.step(1e9);
  const State st = a.save();
  GasSystem b(physics, gas_and_halo());
  b.restore(st);
  for (int k = 0; k < 3; ++k) {
    a.step(1e9);
    b.step(1e9);
  }
  const CollisionlessParticles &pa = a.collisionless().p, &pb = b.collisionless().p;
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.id[i], pb.id[i]);
    ASSERT_EQ(pa.x[i], pb.x[i]) << i;
    ASSERT_EQ(pa.vz[i], pb.vz[i]) << i;
  }
  ASSERT_EQ(a.gas().x, b.gas().x);
}

TEST(Collisionless, RefusedWithoutSelfGravityAndWithEuler) {
  sph::InitialConditions ic;
  add(ic.dark_matter, 1, 1.0, 0.1, {0, 0, 0}, {0, 0, 0});
  EXPECT_THROW(GasSystem(GasPhysics{}, ic), InputError);
  GasPhysics euler = gravity_physics(false);
  euler.sph.integrator.type = sph::IntegratorType::euler;
  EXPECT_THROW(GasSystem(euler, ic), InputError);
}

}  // namespace
}  // namespace orbita::sim
