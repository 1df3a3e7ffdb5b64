// Checkpoint/restart of the coupled model: restore(save()) continues bit-identically (the Model
// contract), for self-gravitating gas and for gas + Wisdom-Holman bodies. Small N (300-500).
#include <gtest/gtest.h>

#include <string>

#include "orbita/core/config.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"

namespace {

using namespace orbita;

const char* kEvrard = R"(
[setup]
type = "evrard"
n_particles = 300
[sph]
av_switch = "cullen_dehnen"
[gravity]
enabled = true
theta = 0.5
)";

const char* kDisc = R"(
[setup]
type = "disc"
n_particles = 500
disc_mass = 0.01
[eos]
type = "locally_isothermal"
[gravity]
star_accretion_radius = 0.3
[nbody]
integrator = "wh"
dt = 0.05
[[bodies]]
name = "star"
mass = 1.0
[[bodies]]
name = "planet"
mass = 0.001
a = 1.0
)";

void expect_restart_identical(const char* scene) {
  Config c1 = Config::parse(scene, "a"), c2 = Config::parse(scene, "b");
  auto a = sim::make_gas_model(sim::make_gas_system(c1.root()));
  auto b = sim::make_gas_model(sim::make_gas_system(c2.root()));
  for (int k = 0; k < 5; ++k) a->step(1e9);
  b->restore(a->save());
  for (int k = 0; k < 5; ++k) {
    a->step(1e9);
    b->step(1e9);
  }
  EXPECT_EQ(a->time(), b->time());
  const GasParticles ga = a->gas(), gb = b->gas();
  ASSERT_EQ(ga.size(), gb.size());
  for (std::size_t i = 0; i < ga.size(); ++i) {
    ASSERT_EQ(ga.x[i], gb.x[i]) << i;
    ASSERT_EQ(ga.vz[i], gb.vz[i]) << i;
    ASSERT_EQ(ga.u[i], gb.u[i]) << i;
  }
  const PointMasses pa = a->bodies(), pb = b->bodies();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    EXPECT_EQ(pa.pos[k], pb.pos[k]);
    EXPECT_EQ(pa.vel[k], pb.vel[k]);
  }
  EXPECT_EQ(a->diagnostics().total(), b->diagnostics().total());
}

TEST(CoupledCheckpoint, SelfGravitatingGasRestartsBitIdentically) {
  expect_restart_identical(kEvrard);
}
TEST(CoupledCheckpoint, DiscWithBodiesRestartsBitIdentically) {
  expect_restart_identical(kDisc);
}

}  // namespace
