// The coupled model on the SPH integrator's individual (block) time steps: bit-identical
// restart (the stored grad-h factors of inactive particles are part of the checkpoint), and the
// Evrard collapse conserving energy with fewer particle updates than global steps would need.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orbita/core/config.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"

namespace {

using namespace orbita;

std::string evrard(int n) {
  return R"(
[setup]
type = "evrard"
n_particles = )" +
         std::to_string(n) + R"(
[sph]
av_switch = "cullen_dehnen"
alpha_min = 0.0
conductivity = true
[integrator]
individual_timesteps = true
[gravity]
enabled = true
theta = 0.5
)";
}

TEST(CoupledBlocks, RestartIsBitIdentical) {
  const std::string scene = evrard(400);
  Config c1 = Config::parse(scene, "a"), c2 = Config::parse(scene, "b");
  auto a = sim::make_gas_system(c1.root());
  auto b = sim::make_gas_system(c2.root());
  for (int k = 0; k < 4; ++k) a->step(1e9);
  b->restore(a->save());
  for (int k = 0; k < 4; ++k) {
    a->step(1e9);
    b->step(1e9);
  }
  // The blocks really subdivided (otherwise this would repeat the global-step test).
  EXPECT_GT(a->substeps(), 2 * a->steps());
  EXPECT_EQ(a->time(), b->time());
  const sph::GasState &ga = a->gas(), &gb = b->gas();
  ASSERT_EQ(ga.size(), gb.size());
  for (std::size_t i = 0; i < ga.size(); ++i) {
    ASSERT_EQ(ga.id[i], gb.id[i]) << i;
    ASSERT_EQ(ga.x[i], gb.x[i]) << i;
    ASSERT_EQ(ga.vz[i], gb.vz[i]) << i;
    ASSERT_EQ(ga.u[i], gb.u[i]) << i;
  }
  EXPECT_EQ(a->conserved().total(), b->conserved().total());
}

// N ~ 1000 to t = 3, energies every 0.1. Bound: 1 % (Phantom: 5.1e-3 at N = 10^4;
// measured ~1e-3 here). Individual steps must cut the work: the mean active fraction per
// substep below 3/4 (measured ~0.4; the dense core steps ~10x more often than the outskirts).
TEST(CoupledBlocks, EvrardEnergyConservedWithFewerUpdates) {
  Config cfg = Config::parse(evrard(1000), "evrard");
  auto sys = sim::make_gas_system(cfg.root());
  const double E0 = sys->conserved().total();
  double max_err = 0;
  for (int k = 1; k <= 30; ++k) {
    sys->run_to(0.1 * k);
    max_err = std::max(max_err, std::abs(sys->conserved().total() - E0) / std::abs(E0));
  }
  const auto& in = *sys;
  const double n = static_cast<double>(sys->gas().size());
  const double fraction =
      static_cast<double>(in.particle_updates()) / (n * static_cast<double>(in.substeps()));
  std::printf(
      "Evrard blocks N=%zu: max |dE/E| = %.3e, %llu blocks, %llu substeps, %.3g updates "
      "(active fraction %.2f)\n",
      sys->gas().size(), max_err, static_cast<unsigned long long>(sys->steps()),
      static_cast<unsigned long long>(in.substeps()), static_cast<double>(in.particle_updates()),
      fraction);
  EXPECT_LT(max_err, 0.01);
  EXPECT_LT(fraction, 0.75);
}

}  // namespace
