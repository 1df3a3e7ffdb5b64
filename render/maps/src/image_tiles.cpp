#include "orbita/maps/image_tiles.hpp"

#include <algorithm>

#include "orbita/core/errors.hpp"

namespace orbita::maps {

RgbImage side_by_side(const std::vector<RgbImage>& parts) {
  if (parts.empty()) throw InputError("render: no pictures to put side by side");
  RgbImage out{0, parts.front().height, {}};
  for (const RgbImage& p : parts) {
    if (p.height != out.height) throw InputError("render: side-by-side pictures differ in height");
    out.width += p.width;
  }
  out.rgb.resize(std::size_t(3) * out.width * out.height);
  int x0 = 0;
  for (const RgbImage& p : parts) {
    for (int y = 0; y < p.height; ++y)
      std::copy_n(p.pixel(0, y), std::size_t(3) * p.width, out.pixel(x0, y));
    x0 += p.width;
  }
  return out;
}

}  // namespace orbita::maps
