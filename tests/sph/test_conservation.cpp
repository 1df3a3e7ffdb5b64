// Momentum and energy conservation of the SPH force forms.
#include <gtest/gtest.h>

#include <cmath>

#include "disordered_box.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

struct MomentumCheck {
  double relative;  // |sum m a| / sum m |a|
};

MomentumCheck net_force(ForceForm form) {
  SphOptions o;
  o.force = form;
  sim::GasSystem sim({o}, test::disordered_box(o, 2000, 3));
  return {test::net_force_fraction(sim.gas())};
}

TEST(Conservation, SymmetricFormConservesMomentumToRoundOff) {
  // Pairwise antisymmetric forces cancel exactly up to summation round-off: 2000 particles
  // x ~60 neighbours, each term O(eps) relative, gives ~1e-16 * sqrt(N) << 1e-13 (the bound).
  EXPECT_LE(net_force(ForceForm::symmetric).relative, 1e-13);
}

TEST(Conservation, LectureFormDoesNotConserveMomentum) {
  // The lecture's -(1/rho_i) sum m_j P_j/rho_j gradW_ij is not antisymmetric in i, j: the net
  // force on a disordered distribution is a finite fraction of the total: measured 2.3e-4 of
  // sum |m a| here, 1e9 times the symmetric form's round-off.
  const double rel = net_force(ForceForm::lecture).relative;
  std::printf("lecture-form net force / sum |force| = %.3e\n", rel);
  EXPECT_GT(rel, 1e-5);
}

TEST(Conservation, LeapfrogConservesEnergyBetterThanEuler) {
  // Inviscid adiabatic evolution of the disordered box conserves total energy (kinetic +
  // thermal) for the symmetric form; leapfrog errors stay at the O(dt^2) level and oscillate,
  // forward Euler drifts secularly. Measured over the same 40 steps at the default courant
  // 0.3 (Phantom's signal speed, max(c_i, c_j) - beta w): leapfrog 1.03e-4, Euler 1.3e-2
  // relative; we require leapfrog < 2e-4 and Euler worse by > 5x.
  auto run = [](IntegratorType it) {
    SphOptions o;
    o.viscosity = false;
    o.conductivity = false;
    o.integrator.type = it;
    sim::GasSystem sim({o}, test::disordered_box(o, 2000, 5));
    const double E0 = sim.conserved().total();
    double worst = 0;
    for (int k = 0; k < 40; ++k) {
      sim.step(1e9);
      worst = std::max(worst, std::abs(sim.conserved().total() / E0 - 1.0));
    }
    return worst;
  };
  const double lf = run(IntegratorType::leapfrog), eu = run(IntegratorType::euler);
  std::printf("energy error over 40 steps: leapfrog %.3e, euler %.3e\n", lf, eu);
  EXPECT_LT(lf, 2e-4);
  EXPECT_GT(eu, 5.0 * lf);
}

TEST(Conservation, ViscosityAndConductivityConserveEnergy) {
  // Dissipative terms turn kinetic into thermal energy pair by pair; the total changes only by
  // the time-integration error (leapfrog, ~1e-5 relative over 40 steps here; bound 1e-4).
  SphOptions o;
  sim::GasSystem sim({o}, test::disordered_box(o, 2000, 9));
  const double E0 = sim.conserved().total(), K0 = sim.conserved().kinetic;
  for (int k = 0; k < 40; ++k) sim.step(1e9);
  EXPECT_NEAR(sim.conserved().total() / E0, 1.0, 1e-4);
  EXPECT_LT(sim.conserved().kinetic, K0);  // viscosity dissipates the random motions
}

}  // namespace
}  // namespace orbita::sph

namespace orbita::sph {
namespace {

TEST(Conservation, AngularMomentumInCentralPotential) {
  // A blob of gas (open boundaries) orbiting a point mass: pair forces act along r_ij and the
  // external force along r_i, and leapfrog kicks/drifts preserve r x v for central forces, so
  // total angular momentum is conserved to round-off (~1e-15 per step); bound 1e-12 after 30
  // steps. Energy (with the external potential) to the integration error, bound 1e-4.
  SphOptions o;
  sim::GasPhysics physics{o};
  physics.external.parts = {gravity::PointMassModel{10.0, 0.0}};
  UniformParams p;
  p.n_particles = 1000;
  p.u = 0.1;
  p.box = Box{{0.8, -0.2, -0.2}, {1.2, 0.2, 0.2}, {false, false, false}};
  InitialConditions ic = uniform_setup(p, o);
  for (std::size_t i = 0; i < ic.gas.size(); ++i) ic.gas.vy[i] = std::sqrt(10.0 / ic.gas.x[i]);
  sim::GasSystem sim(physics, std::move(ic));
  const Conserved c0 = sim.conserved();
  for (int k = 0; k < 30; ++k) sim.step(1e9);
  const Conserved c1 = sim.conserved();
  EXPECT_LT((c1.angular_momentum - c0.angular_momentum).norm() / c0.angular_momentum.norm(), 1e-12);
  EXPECT_NEAR(c1.total() / c0.total(), 1.0, 1e-4);
  EXPECT_LT(c1.potential, 0.0);
}

}  // namespace
}  // namespace orbita::sph
