// The command-line names of the map choices, and the checks of a map request.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/maps/axis.hpp"
#include "orbita/maps/options.hpp"

namespace orbita::maps {
namespace {

TEST(Options, ParsersNameTheValidChoices) {
  EXPECT_EQ(parse_mode("3d"), Mode::view3d);
  EXPECT_EQ(parse_mode("volume"), Mode::volume);
  EXPECT_EQ(parse_mode("profile"), Mode::profile);
  EXPECT_EQ(parse_axis("x"), Axis::x);
  EXPECT_EQ(parse_colour_map("magma"), ColourMap::magma);
  EXPECT_EQ(parse_weight("density"), ProjectionWeight::density);
  try {
    parse_mode("surface");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("slice, column, grid, 3d, volume"), std::string::npos);
  }
  EXPECT_THROW(parse_axis("w"), InputError);
  EXPECT_THROW(parse_colour_map("jet"), InputError);
  EXPECT_THROW(parse_weight("volume"), InputError);
  // to_string gives the names the parsers take.
  for (Mode m : {Mode::slice, Mode::column, Mode::grid, Mode::view3d, Mode::volume, Mode::profile})
    EXPECT_EQ(parse_mode(to_string(m)), m);
  for (ColourMap c :
       {ColourMap::viridis, ColourMap::inferno, ColourMap::magma, ColourMap::diverging})
    EXPECT_EQ(parse_colour_map(to_string(c)), c);
  EXPECT_EQ(to_string(Axis::y), "y");
}

TEST(Options, MapOptionsAreChecked) {
  MapOptions o;
  EXPECT_NO_THROW(validate(o));
  o.resolution = 4;
  EXPECT_THROW(validate(o), InputError);
  o.resolution = 8192;
  EXPECT_NO_THROW(validate(o));
  o.grid_side = 1;
  EXPECT_THROW(validate(o), InputError);
  o.grid_side = 2;
  EXPECT_NO_THROW(validate(o));
  o.field.clear();
  EXPECT_THROW(validate(o), InputError);
}

// Image plane (u, v) and line of sight w of each axis.
TEST(Options, PlaneAxesOfEachLineOfSight) {
  const PlaneAxes x = plane_axes(Axis::x), y = plane_axes(Axis::y), z = plane_axes(Axis::z);
  EXPECT_EQ((std::array<int, 3>{x.u, x.v, x.w}), (std::array<int, 3>{1, 2, 0}));
  EXPECT_EQ((std::array<int, 3>{y.u, y.v, y.w}), (std::array<int, 3>{0, 2, 1}));
  EXPECT_EQ((std::array<int, 3>{z.u, z.v, z.w}), (std::array<int, 3>{0, 1, 2}));
}

}  // namespace
}  // namespace orbita::maps
