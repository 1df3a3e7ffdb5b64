// Toy star (Monaghan & Price 2004): breathing-mode frequency of a 1D polytrope in a harmonic
// potential.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbita/analysis/toy_star.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

TEST(ToyStar, BreathingModeFrequency) {
  // 200 particles, cubic kernel, no viscosity (the flow is smooth), P = rho^2/4, nu = 1,
  // A0 = 0.05. The SPH period is measured from the times at which the fitted A = sum m x v /
  // sum m x^2 crosses zero upwards, averaged over two periods (crossings of A0, the
  // maximum, would hinge on the run's amplitude error). Monaghan & Price (2004) find the
  // breathing mode within ~0.5 % at this resolution; the bound is 1 % (measured: 3e-6).
  SphOptions o;
  o.viscosity = false;
  o.eos.type = EosType::polytropic;
  o.eos.gamma = 2.0;
  o.eos.K = 0.25;
  sim::GasPhysics physics{o};
  physics.external.parts = {gravity::HarmonicModel{1.0}};
  ToyStarParams p;
  p.n_particles = 200;
  p.amplitude = 0.05;
  p.nu = 1.0;
  sim::GasSystem sim(physics, toy_star_setup(p, o));
  auto fitted_A = [&]() {
    const GasState& g = sim.gas();
    double a = 0, b = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      a += g.m[i] * g.x[i] * g.vx[i];
      b += g.m[i] * g.x[i] * g.x[i];
    }
    return a / b;
  };
  const double A0 = fitted_A();
  const double E0 = sim.conserved().total();
  std::vector<double> returns;
  double prev = A0, prev_t = 0;
  double worst_dE = 0;
  while (sim.time() < 14.0 && returns.size() < 3) {
    sim.step(14.0);
    worst_dE = std::max(worst_dE, std::abs(sim.conserved().total() / E0 - 1));
    const double A = fitted_A();
    if (prev < 0 && A >= 0) returns.push_back(prev_t - (sim.time() - prev_t) * prev / (A - prev));
    prev = A;
    prev_t = sim.time();
  }
  ASSERT_EQ(returns.size(), 3u);
  const double period = (returns[2] - returns[0]) / 2.0;
  const double want = analysis::toy_star_period(A0, 0.25, 1.0);
  std::printf("toy star: period %.5f, exact %.5f (linear 2 pi/sqrt 3 = %.5f), max |dE/E0| %.1e\n",
              period, want, 2 * M_PI / std::sqrt(3.0), worst_dE);
  EXPECT_NEAR(period / want, 1.0, 0.01);
  // Inviscid leapfrog: energy error bounded, O(dt^2); measured ~1e-5, bound 1e-4.
  EXPECT_LT(worst_dE, 1e-4);
}

}  // namespace
}  // namespace orbita::sph
