// Scene-file reading of the gravity options.
#include <gtest/gtest.h>

#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/gravity/options.hpp"

namespace orbita::gravity {
namespace {

TEST(GravityOptions, ReadsSceneKeysWithDefaults) {
  Config c = Config::parse("[gravity]\ntheta = 0.4\nsoftening = \"newtonian\"\n", "scene.toml");
  Section root = c.root();
  Section g = root.section("gravity");
  const TreeOptions o = read_tree_options(g);
  EXPECT_DOUBLE_EQ(o.theta, 0.4);
  EXPECT_EQ(o.softening, Softening::newtonian);
  EXPECT_EQ(o.leaf_size, TreeOptions{}.leaf_size);
  EXPECT_NO_THROW(c.finish());
}

TEST(GravityOptions, RejectsBadValues) {
  for (const char* text : {"[gravity]\ntheta = 1.5\n", "[gravity]\nsoftening = \"plummer\"\n",
                           "[gravity]\nleaf_size = 0\n"}) {
    Config c = Config::parse(text, "scene.toml");
    Section root = c.root();
    Section g = root.section("gravity");
    EXPECT_THROW(
        {
          read_tree_options(g);
          c.finish();  // problems are reported together, at the end
        },
        ConfigError)
        << text;
  }
}

}  // namespace
}  // namespace orbita::gravity
