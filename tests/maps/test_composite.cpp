// The gas + stars composite (composite.hpp) and side-by-side frames (image_tiles.hpp).
#include <gtest/gtest.h>

#include "orbita/core/errors.hpp"
#include "orbita/maps/composite.hpp"
#include "orbita/maps/image_tiles.hpp"

namespace orbita::maps {
namespace {

// Two pixels, (0, 0) and (1, 0), with the values given.
Map2D two_pixels(double a, double b) {
  return Map2D{2, 1, 0, 2, 0, 1, {a, b}};
}

TEST(Composite, StarsOverGasByTheirIntensity) {
  const Map2D gas = two_pixels(1.0, 1.0), stars = two_pixels(1.0, 1e-9);
  const ColourScale s{1e-3, 1, true};
  const CompositeLayer g{&gas, s, ColourMap::nebula}, st{&stars, s, ColourMap::stellar};
  const RgbImage img = composite(g, st);
  ASSERT_EQ(img.width, 2);
  ASSERT_EQ(img.height, 1);
  // Full stars: the stellar top colour, brightened by the screen term; no stars: the gas colour.
  const Rgb top = sample(ColourMap::stellar, 1.0), gas_top = sample(ColourMap::nebula, 1.0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GE(img.pixel(0, 0)[c], top[c]);
    EXPECT_EQ(img.pixel(1, 0)[c], gas_top[c]);
  }
  // Stars alone: black where there are none.
  const RgbImage only = composite({}, st);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(only.pixel(1, 0)[c], 0);
  EXPECT_THROW(composite({}, {}), InputError);
  const Map2D other{3, 1, 0, 3, 0, 1, {1, 1, 1}};
  EXPECT_THROW(composite(g, {&other, s, ColourMap::stellar}), InputError);
}

TEST(ImageTiles, SideBySide) {
  RgbImage a{2, 2, std::vector<std::uint8_t>(12, 10)}, b{1, 2, std::vector<std::uint8_t>(6, 20)};
  const RgbImage ab = side_by_side({a, b});
  EXPECT_EQ(ab.width, 3);
  EXPECT_EQ(ab.height, 2);
  EXPECT_EQ(ab.pixel(1, 1)[0], 10);
  EXPECT_EQ(ab.pixel(2, 0)[2], 20);
  EXPECT_THROW(side_by_side({}), InputError);
  EXPECT_THROW(side_by_side({a, RgbImage{1, 1, std::vector<std::uint8_t>(3, 0)}}), InputError);
}

}  // namespace
}  // namespace orbita::maps
