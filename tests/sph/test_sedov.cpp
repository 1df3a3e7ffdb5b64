// Sedov-Taylor blast wave against the self-similar solution.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbita/analysis/sedov.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

TEST(Sedov, ShockRadiusAndEnergyConservation) {
  // 16^3 particles, E = 1 in a cold (P = 1e-5) unit-density medium, gamma = 5/3, run to
  // t = 0.05: R = xi0 (E t^2/rho)^(1/5) = 0.3475 with xi0 = 1.15167 (analysis::SedovTaylor, the
  // similarity solution; Kamm & Timmes 2007 tabulate 1.15167 for gamma = 5/3 in 3D).
  // The shock is located as the peak of the radially binned density (bins of 0.005 = 1.4 % of
  // R): SPH smears the jump over ~2 h but the peak sits at the shock, within 2 % (the bound).
  // Energy: the blast starts from a discontinuous state and the leapfrog error is dominated by
  // the first steps, ~ dt^2; with courant = 0.06 the worst relative error over the run is
  // measured at 1.4e-4 (1.9e-4 at 0.07), bound 2e-4. With the default 0.3 it is
  // about 1e-3 (Courant steps use Phantom's signal speed max(c_i, c_j) - beta w).
  SphOptions o;
  o.integrator.courant = 0.06;
  SedovParams p;
  p.n_particles = 16 * 16 * 16;
  sim::GasSystem sim({o}, sedov_setup(p, o));
  const double E0 = sim.conserved().total();
  double worst = 0;
  const double t_end = 0.05;
  while (sim.time() < t_end) {
    sim.step(t_end);
    worst = std::max(worst, std::abs(sim.conserved().total() / E0 - 1.0));
  }
  const GasState& g = sim.gas();
  const int nb = 100;
  const double rmax = 0.5;
  std::vector<double> sum(nb, 0.0), cnt(nb, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r = std::sqrt(g.x[i] * g.x[i] + g.y[i] * g.y[i] + g.z[i] * g.z[i]);
    const int b = static_cast<int>(r / rmax * nb);
    if (b < nb) {
      sum[b] += g.rho[i];
      cnt[b] += 1;
    }
  }
  int peak = 0;
  for (int b = 0; b < nb; ++b)
    if (cnt[b] > 0 && sum[b] / cnt[b] > sum[peak] / std::max(cnt[peak], 1.0)) peak = b;
  const double r_shock = (peak + 0.5) * rmax / nb;
  const double r_exact = analysis::SedovTaylor(5.0 / 3.0, 3, 1.0, 1.0).shock_radius(t_end);
  std::printf("Sedov: shock at %.4f (exact %.4f), max |dE/E0| = %.2e over %llu steps\n", r_shock,
              r_exact, worst, static_cast<unsigned long long>(sim.steps()));
  EXPECT_NEAR(r_shock / r_exact, 1.0, 0.02);
  EXPECT_LE(worst, 2e-4);
  EXPECT_NEAR(E0, 1.0 + 1e-5 / (2.0 / 3.0), 1e-9);  // injected energy + ambient thermal energy
}

}  // namespace
}  // namespace orbita::sph
