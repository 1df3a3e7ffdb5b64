// "The same physics" for continuing from a file's checkpoint (setups/same_physics.hpp).
#include <gtest/gtest.h>

#include "setups/same_physics.hpp"

using orbita::sim::physics_difference;

namespace {
using Flat = std::vector<std::pair<std::string, std::string>>;
using Map = std::map<std::string, std::string>;
}  // namespace

TEST(SamePhysics, OnlyThePhysicsTablesCount) {
  const Flat run = {{"run.t_end", "2.0"}, {"setup.type", "\"file\""}, {"sph.eta", "1.2"}};
  const Map original = {{"run.t_end", "1.0"}, {"setup.type", "\"sedov\""}, {"sph.eta", "1.2"}};
  EXPECT_FALSE(physics_difference(run, original, false));
}

TEST(SamePhysics, NamesTheFirstKeyThatDiffers) {
  const auto d = physics_difference({{"sph.eta", "1.3"}}, {{"sph.eta", "1.2"}}, false);
  ASSERT_TRUE(d);
  EXPECT_EQ(*d, "sph.eta: 1.3 here, 1.2 in the original");
  EXPECT_TRUE(physics_difference({}, {{"eos.gamma", "1.4"}}, false));
  EXPECT_TRUE(physics_difference({{"external.type", "\"harmonic\""}}, {}, false));
}

TEST(SamePhysics, DisabledGravityAndSinksCountAsAbsent) {
  const Flat run = {
      {"gravity.enabled", "false"}, {"gravity.theta", "0.5"}, {"sinks.enabled", "false"}};
  EXPECT_FALSE(physics_difference(run, {}, false));
  // With point masses the [gravity] table moves them: it counts.
  EXPECT_TRUE(physics_difference(run, {}, true));
  EXPECT_TRUE(physics_difference({{"gravity.enabled", "true"}}, {}, false));
}

TEST(SamePhysics, SetupsThatSetPhysicsNeverMatch) {
  const auto d = physics_difference({}, {{"setup.type", "\"cloud\""}}, false);
  ASSERT_TRUE(d);
  EXPECT_NE(d->find("cloud"), std::string::npos);
}
