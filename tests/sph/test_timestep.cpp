// The Courant and force time-step rules (timestep.hpp, hydro_pair.hpp signal_speed): Phantom's
// signal speed, its floor at c_i and its max(alpha, 1) factor, and the wiring through the force
// loop on a static lattice.
#include <gtest/gtest.h>

#include <cmath>

#include "hydro/hydro_pair.hpp"
#include "hydro/timestep.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

TEST(Timestep, PairSignalSpeedIsPhantoms) {
  // max(c_i, c_j) - beta w with w = v_ij . r_hat (w < 0 approaching). Exact arithmetic.
  EXPECT_EQ(signal_speed(0.0, 1.0, 0.5, 2.0), 1.0);   // static pair: the larger sound speed
  EXPECT_EQ(signal_speed(0.0, 0.5, 1.0, 2.0), 1.0);   // symmetric in the sound speeds
  EXPECT_EQ(signal_speed(-1.0, 1.0, 0.5, 2.0), 3.0);  // approaching at 1: + beta
  EXPECT_EQ(signal_speed(0.25, 1.0, 0.5, 2.0), 0.5);  // receding lowers it
}

GasState one_particle(double h, double c, double vsig, double alpha, double a) {
  GasState s;
  s.resize(1);
  s.h[0] = h;
  s.cs[0] = c;
  s.vsig[0] = vsig;
  s.alpha.assign(1, alpha);  // per particle, as with a viscosity switch
  s.ax[0] = a;
  return s;
}

TEST(Timestep, CourantFloorAlphaFactorAndForceLimit) {
  SphOptions o;
  o.integrator.courant = 0.3;
  o.integrator.force_factor = 0.25;
  // Receding neighbours only (v_sig below c): the step is C h / c.
  EXPECT_DOUBLE_EQ(stable_timestep(o, one_particle(0.1, 2.0, 0.5, 0.0, 0.0)), 0.3 * 0.1 / 2.0);
  EXPECT_DOUBLE_EQ(stable_timestep(o, one_particle(0.1, 2.0, 5.0, 0.0, 0.0)), 0.3 * 0.1 / 5.0);
  // alpha = 2 halves the Courant step; alpha below 1 leaves it.
  EXPECT_DOUBLE_EQ(stable_timestep(o, one_particle(0.1, 2.0, 5.0, 2.0, 0.0)), 0.3 * 0.1 / 10.0);
  EXPECT_DOUBLE_EQ(stable_timestep(o, one_particle(0.1, 2.0, 5.0, 0.5, 0.0)), 0.3 * 0.1 / 5.0);
  // Without per-particle values (no switch) every particle has o.alpha.
  GasState common = one_particle(0.1, 2.0, 5.0, 0.0, 0.0);
  common.alpha.clear();
  o.alpha = 2.0;
  EXPECT_DOUBLE_EQ(stable_timestep(o, common), 0.3 * 0.1 / 10.0);
  // A large acceleration: C_force sqrt(h / |a|) wins.
  EXPECT_DOUBLE_EQ(stable_timestep(o, one_particle(0.1, 2.0, 5.0, 0.0, 1e4)),
                   0.25 * std::sqrt(0.1 / 1e4));
}

TEST(Timestep, StaticLatticeStepIsCourantOverSoundSpeed) {
  // A uniform periodic fcc lattice at rest: every pair has w = 0 and equal c, so the force
  // loop's v_sig is c and the step C h / c (the net forces are round-off, so the force limit
  // sqrt(h/|a|) is far longer). The viscosity's c_i + c_j form would give half this step.
  SphOptions o;
  o.eos.type = EosType::adiabatic;
  UniformParams p;
  p.n_particles = 4000;
  sim::GasSystem sim({o}, uniform_setup(p, o));
  const GasState& g = sim.gas();
  const double want = o.integrator.courant * g.h[0] / g.cs[0];
  EXPECT_NEAR(sim.next_dt() / want, 1.0, 1e-6);  // h and c equal across sites to the h tolerance
  for (std::size_t i = 0; i < g.size(); ++i) ASSERT_DOUBLE_EQ(g.vsig[i], g.cs[i]);
}

}  // namespace
}  // namespace orbita::sph
