// Individual time steps: restart from a checkpoint, and the scene keys.
#include <gtest/gtest.h>

#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

TEST(IndividualTimesteps, RestartFromCheckpointIsBitIdentical) {
  // A checkpoint (src/sim/gas/checkpoint.cpp) holds the ids, every named_arrays() array
  // (dt_stable included) and the clock. Bins and the integer clock are rebuilt at each block
  // start, so nothing else may be needed to continue bit for bit.
  SphOptions o;
  o.integrator.individual_timesteps = true;
  o.av_switch = ViscositySwitch::cullen_dehnen;  // per-particle alpha with per-particle dt
  SedovParams p;
  p.n_particles = 12 * 12 * 12;
  sim::GasSystem a({o}, sedov_setup(p, o));
  auto advance = [](sim::GasSystem& s, int blocks) {
    for (int k = 0; k < blocks; ++k) s.step(s.time() + 0.005);
  };
  advance(a, 4);
  ASSERT_GT(a.substeps(), a.steps());  // several bins were in use
  const sim::State saved = a.save();
  advance(a, 4);

  sim::GasSystem b({o}, sedov_setup(p, o));
  b.restore(saved);
  advance(b, 4);
  ASSERT_EQ(a.time(), b.time());
  ASSERT_EQ(a.gas().size(), b.gas().size());
  for (std::size_t i = 0; i < a.gas().size(); ++i) {
    ASSERT_EQ(a.gas().id[i], b.gas().id[i]);
    ASSERT_EQ(a.gas().x[i], b.gas().x[i]);
    ASSERT_EQ(a.gas().vx[i], b.gas().vx[i]);
    ASSERT_EQ(a.gas().u[i], b.gas().u[i]);
    ASSERT_EQ(a.gas().alpha[i], b.gas().alpha[i]);
    ASSERT_EQ(a.gas().dt_stable[i], b.gas().dt_stable[i]);
  }
}

SphOptions options_from(const std::string& integrator_table, const std::string& sph_table = "") {
  Config c = Config::parse("[sph]\n" + sph_table + "\n[integrator]\n" + integrator_table, "scene");
  SphOptions o = read_options(c.root(), 3);
  c.finish();  // problems are reported together, at the end
  return o;
}

TEST(IndividualTimesteps, SceneKeys) {
  const SphOptions on =
      options_from("individual_timesteps = true\nmax_bins = 12\nbin_difference = 1");
  EXPECT_TRUE(on.integrator.individual_timesteps);
  EXPECT_EQ(on.integrator.max_bins, 12);
  EXPECT_EQ(on.integrator.bin_difference, 1);
  const SphOptions off = options_from("");
  EXPECT_FALSE(off.integrator.individual_timesteps);
  EXPECT_THROW(options_from("individual_timesteps = true\ntype = \"euler\""), ConfigError);
  EXPECT_THROW(options_from("individual_timesteps = true", "h_mode = \"global\""), ConfigError);
  EXPECT_THROW(options_from("individual_timesteps = true\nmax_bins = 0"), ConfigError);
}

}  // namespace
}  // namespace orbita::sph
