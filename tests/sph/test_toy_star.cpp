// Toy star (Monaghan & Price 2004): breathing-mode frequency of a 1D polytrope in a harmonic
// potential.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbita/sph/simulation.hpp"

namespace orbita::sph {
namespace {

// Self-similar solution for gamma = 2: v = A(t) x, rho = H(t) - C(t) x^2 obeys
//   dA/dt = 4 K C - nu^2 - A^2,  dC/dt = -3 A C
// (from the Euler equations; linearised, omega^2 = 3 nu^2, Monaghan & Price 2004). Integrated
// with RK4 to get the period of the same finite-amplitude oscillation.
double exact_period(double A0, double K, double nu) {
  double A = A0, C = nu * nu / (4 * K), t = 0;
  const double dt = 1e-4;
  auto rhs = [&](double a, double c, double& da, double& dc) {
    da = 4 * K * c - nu * nu - a * a;
    dc = -3 * a * c;
  };
  // Period = time between successive upward crossings of A = 0 (the same estimator as applied
  // to the SPH run; A starts at its maximum A0 > 0).
  double first = -1;
  while (t < 100) {
    double k1a, k1c, k2a, k2c, k3a, k3c, k4a, k4c;
    rhs(A, C, k1a, k1c);
    rhs(A + 0.5 * dt * k1a, C + 0.5 * dt * k1c, k2a, k2c);
    rhs(A + 0.5 * dt * k2a, C + 0.5 * dt * k2c, k3a, k3c);
    rhs(A + dt * k3a, C + dt * k3c, k4a, k4c);
    const double An = A + dt / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    C += dt / 6 * (k1c + 2 * k2c + 2 * k3c + k4c);
    if (A < 0 && An >= 0) {
      const double tc = t - dt * A / (An - A);
      if (first >= 0) return tc - first;
      first = tc;
    }
    A = An;
    t += dt;
  }
  return NAN;
}

TEST(ToyStar, BreathingModeFrequency) {
  // 200 particles, cubic kernel, no viscosity (the flow is smooth), P = rho^2/4, nu = 1,
  // A0 = 0.05. The SPH period is measured from the times at which the fitted A = sum m x v /
  // sum m x^2 crosses zero upwards, averaged over two periods (crossings of A0, the
  // maximum, would hinge on the run's amplitude error). Monaghan & Price (2004) find the
  // breathing mode within ~0.5 % at this resolution; the brief asks 1 % (measured: 3e-6).
  SphOptions o;
  o.viscosity = false;
  o.eos.type = EosType::polytropic;
  o.eos.gamma = 2.0;
  o.eos.K = 0.25;
  o.external = ExternalType::harmonic;
  o.external_nu = 1.0;
  ToyStarParams p;
  p.n = 200;
  p.amplitude = 0.05;
  Simulation sim(o, toy_star_setup(p, o));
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
  const double want = exact_period(A0, 0.25, 1.0);
  std::printf("toy star: period %.5f, exact %.5f (linear 2 pi/sqrt 3 = %.5f), max |dE/E0| %.1e\n",
              period, want, 2 * M_PI / std::sqrt(3.0), worst_dE);
  EXPECT_NEAR(period / want, 1.0, 0.01);
  // Inviscid leapfrog: energy error bounded, O(dt^2); measured ~1e-5, bound 1e-4.
  EXPECT_LT(worst_dE, 1e-4);
}

}  // namespace
}  // namespace orbita::sph
