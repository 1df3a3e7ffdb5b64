// Checkpoint/restart: copying the state arrays and clock into a fresh run continues bit for bit.
#include <gtest/gtest.h>

#include "orbita/sph/simulation.hpp"

namespace orbita::sph {
namespace {

TEST(Restart, ContinuesBitIdentically) {
  SphOptions o;
  o.av_switch = ViscositySwitch::cullen_dehnen;  // exercises alpha and divv_prev state
  SodParams p;
  p.n = 450;
  o.eos.gamma = 1.4;
  Simulation a(o, sod_setup(p, o));
  for (int k = 0; k < 30; ++k) a.step(1.0);
  const GasState saved = a.gas();
  const double t = a.time(), dt = a.next_dt();
  const auto steps = a.steps();
  for (int k = 0; k < 30; ++k) a.step(1.0);

  Simulation b(o, sod_setup(p, o));
  b.gas() = saved;
  b.set_clock(t, dt, steps);
  b.hydro().set_global_h(a.hydro().global_h());
  for (int k = 0; k < 30; ++k) b.step(1.0);
  ASSERT_EQ(a.time(), b.time());
  ASSERT_EQ(a.gas().size(), b.gas().size());
  for (std::size_t i = 0; i < a.gas().size(); ++i) {
    ASSERT_EQ(a.gas().id[i], b.gas().id[i]);
    ASSERT_EQ(a.gas().x[i], b.gas().x[i]);
    ASSERT_EQ(a.gas().vx[i], b.gas().vx[i]);
    ASSERT_EQ(a.gas().u[i], b.gas().u[i]);
    ASSERT_EQ(a.gas().alpha[i], b.gas().alpha[i]);
  }
}

}  // namespace
}  // namespace orbita::sph
