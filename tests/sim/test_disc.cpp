// Disc + planet coupling: the planet on the Wisdom-Holman map, the gas by leapfrog, gas-point
// forces as a mid-step kick on both (src/sim/coupling/coupled_system.hpp). Modest N (1,000 gas
// particles, 100 WH steps of P/200) for the CI budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "orbita/core/config.hpp"
#include "orbita/nbody/integrator.hpp"
#include "orbita/nbody/options.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"

namespace {

using namespace orbita;

std::string disc_scene(double disc_mass, bool gas_on_points) {
  return std::string(R"(
[setup]
type = "disc"
n_particles = 1000
disc_mass = )") +
         std::to_string(disc_mass) + R"(
r_in = 0.5
r_out = 2.0
p = 1.0
aspect_ratio = 0.05
alpha_ss = 0.005
[eos]
type = "locally_isothermal"
q = 0.25
[sph]
av_switch = "none"
[gravity]
enabled = true
theta = 0.5
point_softening = 0.02
star_accretion_radius = 0.2
gas_on_points = )" +
         (gas_on_points ? "true" : "false") + R"(
[nbody]
integrator = "wh"
splitting = "dkd"
dt = 0.031415926535897934
[[bodies]]
name = "star"
mass = 1.0
[[bodies]]
name = "planet"
mass = 0.001
a = 1.0
e = 0.05
)";
}

double semi_major_axis(const PointMasses& b) {
  const Vec3 r = b.pos[1] - b.pos[0], v = b.vel[1] - b.vel[0];
  const double mu = b.mass[0] + b.mass[1];
  return 1.0 / (2.0 / r.norm() - v.squaredNorm() / mu);
}

constexpr int kSteps = 100;

// Passive gas (its gravity on the bodies switched off): the bodies must follow the pure WH orbit.
// Not bit-for-bit: with an external force set, the WH kick also updates the Jacobi centre-of-mass
// velocity by h * a_cm, where a_cm is the round-off residual (~1e-17) of the internal forces; so
// the bound is round-off accumulated over 100 steps: 1e-12 relative in position.
TEST(Disc, PassiveGasLeavesThePureNBodyOrbit) {
  Config cfg = Config::parse(disc_scene(1e-3, false), "disc");
  auto model = sim::make_gas_model(sim::make_gas_system(cfg.root()));
  Config ref_cfg = Config::parse(disc_scene(1e-3, false), "disc_ref");
  const nbody::Options opts = nbody::parse_options(ref_cfg.root().section("nbody"));
  auto wh = nbody::make_integrator(opts);
  wh->init(nbody::read_bodies(ref_cfg.root(), opts), 0.0);
  for (int k = 0; k < kSteps; ++k) {
    model->step(1e9);
    wh->step();
  }
  const PointMasses a = model->bodies(), b = wh->synchronised();
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(model->time(), wh->time());
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT((a.pos[i] - b.pos[i]).norm(), 1e-12) << "body " << i;
    EXPECT_LT((a.vel[i] - b.vel[i]).norm(), 1e-12) << "body " << i;
    EXPECT_EQ(a.mass[i], b.mass[i]);
  }
  // The gas is really there and orbiting (it is not a trivial run).
  EXPECT_GT(model->gas().size(), 900u);
}

// With a disc of 10 Jupiter masses acting on the planet, a changes (the disc's potential adds a
// non-Keplerian term) but smoothly. Bounds on step-to-step jumps |da|/a: below 2e-4 (the measured
// maximum at this N is 1.5e-4, median 7e-5), and no jump above 10 times the median. A
// discreteness kick, one gas particle (m = 1e-5) passing the planet at the softening length 0.02,
// gives dv ~ G m dt / eps^2 ~ 8e-4 and |da|/a ~ 2 dv / v ~ 1.6e-3, which either bound catches.
TEST(Disc, SemiMajorAxisChangesSmoothlyWithGas) {
  Config cfg = Config::parse(disc_scene(1e-2, true), "disc");
  auto model = sim::make_gas_model(sim::make_gas_system(cfg.root()));
  std::vector<double> a{semi_major_axis(model->bodies())}, jumps;
  const double E0 = model->diagnostics().total();
  for (int k = 0; k < kSteps; ++k) {
    model->step(1e9);
    a.push_back(semi_major_axis(model->bodies()));
    jumps.push_back(std::abs(a.back() - a[a.size() - 2]) / a.front());
  }
  std::vector<double> sorted = jumps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double worst = *std::max_element(jumps.begin(), jumps.end());
  const double dE = std::abs(model->diagnostics().total() - E0) / std::abs(E0);
  std::printf("disc: a %.6f -> %.6f, median |da|/a per step %.2e, max %.2e, |dE/E| %.2e\n",
              a.front(), a.back(), median, worst, dE);
  EXPECT_LT(worst, 2e-4);
  EXPECT_LT(worst, 10.0 * median);
  EXPECT_GT(median, 0.0);  // the disc does act on the planet
}

}  // namespace
