#include "orbita/maps/rgb_image.hpp"

#include <cmath>
#include <string>

#include "orbita/core/errors.hpp"

namespace orbita::maps {

double rms_difference(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("images differ in size: " + std::to_string(a.width) + "x" +
                     std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                     std::to_string(b.height));
  double s = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) {
    const double d = double(a.rgb[k]) - double(b.rgb[k]);
    s += d * d;
  }
  return a.rgb.empty() ? 0.0 : std::sqrt(s / double(a.rgb.size()));
}

}  // namespace orbita::maps
