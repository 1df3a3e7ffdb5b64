#pragma once
// 8-bit RGB pictures, and how far two of them differ.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace orbita::maps {

// 8-bit RGB, rows top to bottom (PNG order).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 * width * height

  std::uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + 3 * (std::size_t(y) * width + x);
  }
};

// Root-mean-square difference of two equally sized images, per channel, in 0..255 units.
// Throws InputError when the sizes differ.
double rms_difference(const RgbImage& a, const RgbImage& b);

// How two equally sized images differ, in units of the full channel range (|a - b| / 255 per
// channel, so 0..1). Throws InputError when the sizes differ.
struct ImageDifference {
  double mean = 0;           // mean over pixels and channels
  double max = 0;            // largest channel difference
  double fraction_over = 0;  // pixels whose largest channel difference exceeds `threshold`
};
ImageDifference image_difference(const RgbImage& a, const RgbImage& b, double threshold = 0.1);

// A picture of |a - b|: each pixel grey at its largest channel difference, black where equal and
// white at the full range (optionally amplified by `gain`, clamped). For looking at a failed
// comparison. Throws InputError when the sizes differ.
RgbImage difference_image(const RgbImage& a, const RgbImage& b, double gain = 1.0);

}  // namespace orbita::maps
