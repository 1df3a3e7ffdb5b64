// The rotating cloud of scenes/cloud_collapse.toml, reduced for the CI budget (N ~ 1,000, a lower
// sink threshold so the first sink forms in a modest number of steps): the collapse forms at
// least one sink by the Bate, Bonnell & Price (1995) criteria (sim::create_sink: density
// threshold, converging flow, bound group with alpha <= 1/2 and alpha + beta <= 1), and the sink
// creation and accretion passes conserve mass and angular momentum (gas orbital + sink orbital +
// spin) to round-off.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "orbita/core/config.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"

namespace {

using namespace orbita;

const char* kCloud = R"(
[setup]
type = "cloud"
n_particles = 1000
alpha_thermal = 0.26
beta_rotation = 0.16
amplitude = 0.1
[sph]
alpha_min = 0.1
av_switch = "cullen_dehnen"
[eos]
type = "barotropic"
rho_crit = 2000.0
gamma = 1.4
[gravity]
enabled = true
theta = 0.5
[sinks]
rho_threshold = 40.0
radius = 0.08
)";

// Sums of the removed and the receiving quantities, each over ~N = 10^3 terms of size at most
// m |x| |v| (L) or m (M): the floating-point error of one such sum is below N eps = 1.1e-13 of
// the sum of magnitudes, so 2.5e-13 (before and after sums, plus the few operations of absorb())
// is the round-off bound for one pass.
constexpr double kRoundOff = 2.5e-13;

TEST(CloudSinks, CollapseFormsSinksAndAccretionConservesMassAndAngularMomentum) {
  Config cfg = Config::parse(kCloud, "cloud");
  auto sys = sim::make_gas_system(cfg.root());
  cfg.finish();
  const sph::GasState& g0 = sys->gas();
  double M0 = 0, Lscale = 0;
  for (std::size_t i = 0; i < g0.size(); ++i) {
    M0 += g0.m[i];
    Lscale +=
        g0.m[i] * std::hypot(g0.x[i], g0.y[i], g0.z[i]) * std::hypot(g0.vx[i], g0.vy[i], g0.vz[i]);
  }
  // Until the first sink has accreted a few times (or t = 2, ~1.8 free-fall times).
  while (sys->time() < 2.0 && sys->accretion_ledger()->events < 4) sys->step(2.0);
  const auto& led = *sys->accretion_ledger();
  const PointMasses& s = sys->bodies();
  double M = 0;
  for (double m : sys->gas().m) M += m;
  for (double m : s.mass) M += m;
  std::printf(
      "cloud N=%zu: t = %.3f, %zu sinks, %llu passes removed %llu particles, max |dM| = "
      "%.2e, max |dL| = %.2e (L scale %.3f), steps %llu\n",
      g0.size() + led.accreted, sys->time(), s.size(), static_cast<unsigned long long>(led.events),
      static_cast<unsigned long long>(led.accreted), led.max_mass_change, led.max_L_change, Lscale,
      static_cast<unsigned long long>(sys->steps()));
  for (const auto& m : sys->take_messages()) std::printf("  %s\n", m.c_str());
  ASSERT_GE(s.size(), 1u);
  EXPECT_GE(led.events, 2u);  // creation plus at least one accretion pass
  EXPECT_LT(sys->time(), 2.0);
  EXPECT_LE(led.max_mass_change, kRoundOff * M0);
  EXPECT_LE(led.max_L_change, kRoundOff * Lscale);
  // Mass moves between gas and sinks only: the total over the whole run to round-off.
  EXPECT_NEAR(M, M0, kRoundOff * M0);
  for (std::size_t k = 0; k < s.size(); ++k) EXPECT_GT(s.mass[k], 0.0);
}

}  // namespace
