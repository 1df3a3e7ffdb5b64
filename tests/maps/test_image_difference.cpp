// The image metrics of the physics image regression (rgb_image.hpp): mean and largest channel
// difference, the fraction of pixels over a threshold, and the difference picture.
#include <gtest/gtest.h>

#include "orbita/core/errors.hpp"
#include "orbita/maps/rgb_image.hpp"

namespace orbita::maps {
namespace {

RgbImage grey(int w, int h, std::uint8_t v) {
  return {w, h, std::vector<std::uint8_t>(3 * std::size_t(w) * h, v)};
}

TEST(ImageDifference, MeanMaxAndFractionOverInChannelRangeUnits) {
  const RgbImage a = grey(10, 10, 100);
  EXPECT_EQ(image_difference(a, a).mean, 0.0);
  EXPECT_EQ(image_difference(a, a).fraction_over, 0.0);
  RgbImage b = a;
  b.pixel(3, 4)[1] = 100 + 51;  // one channel of one pixel off by 0.2 of the range
  b.pixel(5, 5)[0] = 100 - 20;  // and one by 20 levels (0.078)
  const ImageDifference d = image_difference(a, b, 0.1);
  EXPECT_NEAR(d.mean, (51.0 + 20.0) / 255.0 / 300.0, 1e-15);
  EXPECT_NEAR(d.max, 0.2, 1e-15);
  EXPECT_NEAR(d.fraction_over, 0.01, 1e-15);  // only the first exceeds 0.1
  EXPECT_NEAR(image_difference(a, b, 0.05).fraction_over, 0.02, 1e-15);
  const RgbImage diff = difference_image(a, b, 2.0);
  EXPECT_EQ(diff.pixel(3, 4)[0], 102);  // 2 x 51, grey
  EXPECT_EQ(diff.pixel(3, 4)[2], 102);
  EXPECT_EQ(diff.pixel(5, 5)[1], 40);
  EXPECT_EQ(diff.pixel(0, 0)[0], 0);
  EXPECT_EQ(difference_image(a, grey(10, 10, 0), 4.0).pixel(1, 1)[0], 255);  // clamped
  EXPECT_THROW(image_difference(a, grey(10, 9, 100)), InputError);
  EXPECT_THROW(difference_image(a, grey(9, 10, 100)), InputError);
}

}  // namespace
}  // namespace orbita::maps
