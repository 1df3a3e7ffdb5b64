// Individual power-of-two time steps (integrator.hpp) on the Sedov-Taylor blast, whose stable
// steps span decades (hot centre, cold ambient gas): bins spread, the result against the
// global-step run and the self-similar solution, energy conservation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

constexpr double kEnd = 0.05;
// R = xi0 (E t^2 / rho)^(1/5), xi0 = 1.15167 for gamma = 5/3 in 3D (test_sedov.cpp).
const double kExact = 1.15167 * std::pow(kEnd * kEnd, 0.2);

// Shock radius as the peak of the radially binned mean density, bins of 0.005 = 1.4 % of R
// (as in test_sedov.cpp).
double shock_radius(const GasState& g) {
  const int nb = 100;
  const double rmax = 0.5;
  std::vector<double> sum(nb, 0.0), cnt(nb, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r = std::sqrt(g.x[i] * g.x[i] + g.y[i] * g.y[i] + g.z[i] * g.z[i]);
    const int b = static_cast<int>(r / rmax * nb);
    if (b < nb) sum[b] += g.rho[i], cnt[b] += 1;
  }
  int peak = 0;
  for (int b = 0; b < nb; ++b)
    if (cnt[b] > 0 && sum[b] / cnt[b] > sum[peak] / std::max(cnt[peak], 1.0)) peak = b;
  return (peak + 0.5) * rmax / nb;
}

struct SedovRun {
  double r_shock = 0, worst_dE = 0, kinetic_fraction = 0;
  std::uint64_t substeps = 0, updates = 0;
  int bins = 0;
};

// 16^3 particles, E = 1 (the setup of test_sedov.cpp), outputs every 0.0025: with individual
// steps every output ends a block, as in a run writing snapshots.
SedovRun sedov(bool individual, double courant) {
  SphOptions o;
  o.integrator.courant = courant;
  o.integrator.individual_timesteps = individual;
  SedovParams p;
  p.n_particles = 16 * 16 * 16;
  sim::GasSystem sim({o}, sedov_setup(p, o));
  const double E0 = sim.conserved().total();
  SedovRun r;
  std::vector<std::uint64_t> started(64, 0);
  for (int k = 1; k <= 20; ++k) {
    const double t_out = kEnd * k / 20;
    while (sim.time() < t_out) {
      sim.step(t_out);
      r.worst_dE = std::max(r.worst_dE, std::abs(sim.conserved().total() / E0 - 1.0));
      const auto& h = sim.bin_histogram();
      for (std::size_t b = 0; b < h.size(); ++b) started[b] += h[b];
    }
  }
  for (auto c : started) r.bins += c > 0;
  r.r_shock = shock_radius(sim.gas());
  r.kinetic_fraction = sim.conserved().kinetic / E0;
  r.substeps = sim.substeps();
  r.updates = sim.particle_updates();
  std::printf(
      "sedov %s courant %.2f: shock %.4f (exact %.4f), max |dE/E0| %.2e, E_kin/E %.4f, "
      "%llu substeps, %.3g particle updates, %d bins occupied\n",
      individual ? "individual" : "global", courant, r.r_shock, kExact, r.worst_dE,
      r.kinetic_fraction, static_cast<unsigned long long>(r.substeps),
      static_cast<double>(r.updates), r.bins);
  return r;
}

TEST(IndividualTimesteps, SedovMatchesGlobalStepsAndSelfSimilarSolution) {
  const SedovRun ind = sedov(true, 0.3);
  const SedovRun glob = sedov(false, 0.3);
  // The blast's stable steps span > 10^3 (hot centre vs cold ambient gas): several bins must
  // really be used (measured: 3), or the test exercises nothing.
  EXPECT_GE(ind.bins, 3);
  // Shock radius within 2 % of the self-similar solution (the bound of test_sedov.cpp) and within
  // one density bin (1.4 %) of the global-step run: 2 %.
  EXPECT_NEAR(ind.r_shock / kExact, 1.0, 0.02);
  EXPECT_NEAR(ind.r_shock / glob.r_shock, 1.0, 0.02);
  // Kinetic energy fraction of the blast (the partition of E between u and v) agrees with the
  // global-step run to 2 % (measured 0.1 %): the bins change the integration, not the solution.
  EXPECT_NEAR(ind.kinetic_fraction / glob.kinetic_fraction, 1.0, 0.02);
  // The point of the exercise: fewer particle updates (measured 0.67 of the global run).
  EXPECT_LT(static_cast<double>(ind.updates), 0.75 * static_cast<double>(glob.updates));
  // Energy: measured 1.3e-3 with individual steps against 7.8e-4 with global steps at this
  // courant. The excess is the artificial conductivity at the initial u jump (x 1e5): a hot
  // particle and its colder neighbour one bin coarser integrate the same pairwise heat flux
  // with different quadrature nodes; without conductivity the individual run gives 2.2e-4
  // (docs/sph.md). Bound 2e-3: ~50 % above the measurement.
  EXPECT_LE(ind.worst_dE, 2e-3);
}

TEST(IndividualTimesteps, SedovEnergyAtSmallCourant) {
  // The Sedov energy bound 2e-4 is stated for global steps (test_sedov: 1.4e-4 at
  // courant 0.06). With individual steps at courant 0.1 the measured error is 1.2e-4; the error
  // falls roughly as courant^2 (1.3e-3 at 0.3), the order of the leapfrog. Bound 2e-4 here too.
  const SedovRun ind = sedov(true, 0.1);
  EXPECT_GE(ind.bins, 3);
  EXPECT_NEAR(ind.r_shock / kExact, 1.0, 0.02);
  EXPECT_LE(ind.worst_dE, 2e-4);
}

}  // namespace
}  // namespace orbita::sph
