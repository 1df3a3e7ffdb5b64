// The optional GasState arrays (alpha, zeta, bin, tick_*): empty when the run's physics does not
// use them, in the checkpoint all the same with the values they imply, and a run restored from
// such a checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

SedovParams small_sedov() {
  SedovParams p;
  p.n_particles = 10 * 10 * 10;
  return p;
}

TEST(OptionalArrays, EmptyWithoutTheirPhysicsAndCheckpointedAsImplied) {
  SphOptions o;  // no viscosity switch, global steps, no self-gravity
  o.alpha = 0.8;
  sim::GasSystem a({o}, sedov_setup(small_sedov(), o));
  const std::size_t n = a.gas().size();
  for (int k = 0; k < 3; ++k) a.step(1.0);
  EXPECT_TRUE(a.gas().alpha.empty());
  EXPECT_TRUE(a.gas().zeta.empty());
  EXPECT_TRUE(a.gas().bin.empty());
  EXPECT_TRUE(a.gas().tick_begin.empty());
  EXPECT_TRUE(a.gas().tick_end.empty());
  const sim::State saved = a.save();
  EXPECT_EQ(saved.at("sph_alpha"), std::vector<double>(n, 0.8));
  EXPECT_EQ(saved.at("sph_zeta"), std::vector<double>(n, 0.0));
  EXPECT_EQ(saved.at("sph_x"), a.gas().x);
  for (int k = 0; k < 3; ++k) a.step(1.0);

  sim::GasSystem b({o}, sedov_setup(small_sedov(), o));
  b.restore(saved);
  EXPECT_TRUE(b.gas().alpha.empty());
  for (int k = 0; k < 3; ++k) b.step(1.0);
  ASSERT_EQ(a.time(), b.time());
  ASSERT_EQ(a.gas().size(), b.gas().size());
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(a.gas().x[i], b.gas().x[i]);
    ASSERT_EQ(a.gas().vx[i], b.gas().vx[i]);
    ASSERT_EQ(a.gas().u[i], b.gas().u[i]);
    ASSERT_EQ(a.gas().h[i], b.gas().h[i]);
  }
}

TEST(OptionalArrays, InUseWithTheirPhysics) {
  SphOptions o;
  o.av_switch = ViscositySwitch::cullen_dehnen;
  o.integrator.individual_timesteps = true;
  sim::GasSystem a({o}, sedov_setup(small_sedov(), o));
  const std::size_t n = a.gas().size();
  EXPECT_EQ(a.gas().alpha.size(), n);
  a.step(1.0);
  EXPECT_EQ(a.gas().alpha.size(), n);
  EXPECT_EQ(a.gas().bin.size(), n);
  EXPECT_EQ(a.gas().tick_end.size(), n);
  EXPECT_TRUE(a.gas().zeta.empty());  // no self-gravity
}

TEST(OptionalArrays, ResizeAndPermuteKeepAnEmptyArrayEmpty) {
  GasState s;
  s.resize(4);
  EXPECT_TRUE(s.alpha.empty());
  s.alpha.assign(4, 0.5);
  s.alpha[3] = 0.25;
  s.permute({3, 2, 1, 0});
  EXPECT_TRUE(s.zeta.empty());
  EXPECT_TRUE(s.bin.empty());
  ASSERT_EQ(s.alpha.size(), 4u);
  EXPECT_EQ(s.alpha[0], 0.25);
  s.resize(6);
  EXPECT_EQ(s.alpha.size(), 6u);
  EXPECT_TRUE(s.zeta.empty());
  EXPECT_TRUE(s.tick_begin.empty());
}

}  // namespace
}  // namespace orbita::sph
