#include "orbita/maps/map2d.hpp"

namespace orbita::maps {

double Map2D::integral() const {
  double s = 0;
  for (double x : v) s += x;
  return s * dx() * dy();
}

}  // namespace orbita::maps
