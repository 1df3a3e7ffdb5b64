#include "orbita/maps/extent.hpp"

#include <algorithm>

namespace orbita::maps {

void Extent::include(double x, double y) {
  if (!set) {
    x0 = x1 = x;
    y0 = y1 = y;
    set = true;
  }
  x0 = std::min(x0, x);
  x1 = std::max(x1, x);
  y0 = std::min(y0, y);
  y1 = std::max(y1, y);
}

Extent Extent::padded_square(double frac) const {
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  double half = 0.5 * std::max(x1 - x0, y1 - y0) * (1 + 2 * frac);
  if (!(half > 0)) half = 1.0;
  return {cx - half, cx + half, cy - half, cy + half, true};
}

}  // namespace orbita::maps
