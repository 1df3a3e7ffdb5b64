#include "orbita/maps/rgb_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "orbita/core/errors.hpp"

namespace orbita::maps {

namespace {

void check_sizes(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("images differ in size: " + std::to_string(a.width) + "x" +
                     std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                     std::to_string(b.height));
}

// Largest channel difference of pixel k, 0..255.
int pixel_difference(const RgbImage& a, const RgbImage& b, std::size_t k) {
  int d = 0;
  for (std::size_t c = 3 * k; c < 3 * k + 3; ++c)
    d = std::max(d, std::abs(int(a.rgb[c]) - int(b.rgb[c])));
  return d;
}

}  // namespace

ImageDifference image_difference(const RgbImage& a, const RgbImage& b, double threshold) {
  check_sizes(a, b);
  ImageDifference d;
  const std::size_t pixels = a.rgb.size() / 3;
  if (pixels == 0) return d;
  double sum = 0;
  std::size_t over = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) sum += std::abs(int(a.rgb[k]) - int(b.rgb[k]));
  for (std::size_t k = 0; k < pixels; ++k) {
    const double p = pixel_difference(a, b, k) / 255.0;
    d.max = std::max(d.max, p);
    over += p > threshold;
  }
  d.mean = sum / (255.0 * double(a.rgb.size()));
  d.fraction_over = double(over) / double(pixels);
  return d;
}

RgbImage difference_image(const RgbImage& a, const RgbImage& b, double gain) {
  check_sizes(a, b);
  RgbImage out{a.width, a.height, std::vector<std::uint8_t>(a.rgb.size())};
  for (std::size_t k = 0; k < a.rgb.size() / 3; ++k) {
    const auto v = static_cast<std::uint8_t>(std::min(255.0, gain * pixel_difference(a, b, k)));
    std::fill_n(out.rgb.begin() + std::ptrdiff_t(3 * k), 3, v);
  }
  return out;
}

double rms_difference(const RgbImage& a, const RgbImage& b) {
  check_sizes(a, b);
  double s = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) {
    const double d = double(a.rgb[k]) - double(b.rgb[k]);
    s += d * d;
  }
  return a.rgb.empty() ? 0.0 : std::sqrt(s / double(a.rgb.size()));
}

}  // namespace orbita::maps
