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

}  // namespace orbita::maps
