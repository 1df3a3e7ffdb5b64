// Checkpoint/restart: a fresh run restored from save() continues bit for bit.
#include <gtest/gtest.h>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

TEST(Restart, ContinuesBitIdentically) {
  SphOptions o;
  o.av_switch = ViscositySwitch::cullen_dehnen;  // exercises alpha and divv_prev state
  SodParams p;
  p.n_particles = 450;
  o.eos.gamma = 1.4;
  sim::GasSystem a({o}, sod_setup(p, o));
  for (int k = 0; k < 30; ++k) a.step(1.0);
  const sim::State saved = a.save();
  for (int k = 0; k < 30; ++k) a.step(1.0);

  sim::GasSystem b({o}, sod_setup(p, o));
  b.restore(saved);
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

#include <omp.h>

namespace orbita::sph {
namespace {

TEST(Threads, ParallelRunIsBitIdenticalToSerial) {
  // Each particle's sums are formed by one thread in the tree's candidate order, so the result
  // must not depend on the thread count; a data race would show up as a difference. 5832
  // particles is above the serial cut-off (4000), so the OpenMP loops really run in parallel.
  auto run = [](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    SphOptions o;
    o.av_switch = ViscositySwitch::cullen_dehnen;
    SedovParams p;
    p.n_particles = 18 * 18 * 18;
    sim::GasSystem sim({o}, sedov_setup(p, o));
    for (int k = 0; k < 5; ++k) sim.step(1.0);
    omp_set_num_threads(saved);
    return sim.gas();
  };
  const GasState a = run(1), b = run(2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.x[i], b.x[i]);
    ASSERT_EQ(a.h[i], b.h[i]);
    ASSERT_EQ(a.u[i], b.u[i]);
    ASSERT_EQ(a.vz[i], b.vz[i]);
  }
}

}  // namespace
}  // namespace orbita::sph
