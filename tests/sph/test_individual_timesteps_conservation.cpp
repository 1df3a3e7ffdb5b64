// Individual time steps: momentum conservation and consistency with the global leapfrog.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

// Periodic box, displaced particles, random velocities and a hot spot (u up to 400x the
// ambient): every force term is active and the stable steps span a factor ~20 (5 bins).
InitialConditions hot_spot_box(const SphOptions& o) {
  UniformParams p;
  p.n_particles = 2000;
  InitialConditions ic = uniform_setup(p, o);
  std::mt19937 rng(3);
  const double dx = std::cbrt(1.0 / ic.gas.size());
  std::uniform_real_distribution<double> d(-0.25 * dx, 0.25 * dx), v(-0.3, 0.3);
  GasState& g = ic.gas;
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.x[i] += d(rng), g.y[i] += d(rng), g.z[i] += d(rng);
    g.vx[i] = v(rng), g.vy[i] = v(rng), g.vz[i] = v(rng);
    const double r2 = g.x[i] * g.x[i] + g.y[i] * g.y[i] + g.z[i] * g.z[i];
    g.u[i] = 1.0 + 400.0 * std::exp(-r2 / 0.01);
  }
  return ic;
}

struct MomentumRun {
  double dP = 0;  // |P(t) - P(0)| / sum m |v(0)|
  int bins = 0;
};

MomentumRun momentum_drift(bool individual, double courant) {
  SphOptions o;
  o.integrator.individual_timesteps = individual;
  o.integrator.courant = courant;
  sim::GasSystem sim({o}, hot_spot_box(o));
  const Conserved c0 = sim.conserved();
  double scale = 0;
  const GasState& g = sim.gas();
  for (std::size_t i = 0; i < g.size(); ++i)
    scale += g.m[i] * std::sqrt(g.vx[i] * g.vx[i] + g.vy[i] * g.vy[i] + g.vz[i] * g.vz[i]);
  std::vector<std::uint64_t> started(64, 0);
  for (int k = 1; k <= 10; ++k) {
    while (sim.time() < 0.01 * k) {
      sim.step(0.01 * k);
      const auto& h = sim.bin_histogram();
      for (std::size_t b = 0; b < h.size(); ++b) started[b] += h[b];
    }
  }
  MomentumRun r;
  r.dP = (sim.conserved().momentum - c0.momentum).norm() / scale;
  for (auto c : started) r.bins += c > 0;
  std::printf("hot-spot box, %s steps, courant %.2f: |dP|/sum m|v| = %.2e, %d bins\n",
              individual ? "individual" : "global", courant, r.dP, r.bins);
  return r;
}

TEST(IndividualTimesteps, MomentumErrorIsSecondOrderInTheStep) {
  // Global steps: the symmetric pair force cancels exactly, round-off only (1e-13 as in
  // test_conservation.cpp).
  EXPECT_LE(momentum_drift(false, 0.3).dP, 1e-13);
  // Individual steps: a pair across two bins is evaluated at the finer particle's step ends
  // only on one side, so Newton's third law holds per evaluation but not per kick: the scheme
  // (Phantom's) conserves momentum only to its truncation error, second order in dt. Measured
  // 1.0e-4 at courant 0.3 and 2.7e-5 at 0.15 (ratio 0.27; 0.25 for exact second order).
  // Bounds: 3e-4 (factor ~3 above the measurement) and a ratio below 0.4 (at least ~1.3th
  // order), which an inconsistent kick (first-order error) would fail.
  const MomentumRun coarse = momentum_drift(true, 0.3);
  const MomentumRun fine = momentum_drift(true, 0.15);
  EXPECT_GE(coarse.bins, 3);
  EXPECT_LE(coarse.dP, 3e-4);
  EXPECT_LE(fine.dP, 0.4 * coarse.dP);
}

TEST(IndividualTimesteps, SingleBinBlockIsTheGlobalLeapfrogBitForBit) {
  // A block no longer than every particle's stable step puts everyone in bin 0: the block must
  // then be exactly one global KDK step (same operations in the same order).
  SphOptions og, oi;
  oi.integrator.individual_timesteps = true;
  sim::GasSystem glob({og}, hot_spot_box(og));
  sim::GasSystem ind({oi}, hot_spot_box(oi));
  // Steps of half the first stable step: below every particle's stable step for these few
  // steps, so the global run takes exactly these steps and the blocks are single-bin.
  const double dt0 = 0.5 * glob.next_dt();
  for (int k = 1; k <= 3; ++k) {
    glob.step(k * dt0);
    ind.step(k * dt0);
    ASSERT_EQ(glob.steps(), static_cast<std::uint64_t>(k));
    ASSERT_EQ(ind.substeps(), static_cast<std::uint64_t>(k));
  }
  const GasState &a = glob.gas(), &b = ind.gas();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.x[i], b.x[i]);
    ASSERT_EQ(a.vy[i], b.vy[i]);
    ASSERT_EQ(a.u[i], b.u[i]);
    ASSERT_EQ(a.h[i], b.h[i]);
  }
}

}  // namespace
}  // namespace orbita::sph
