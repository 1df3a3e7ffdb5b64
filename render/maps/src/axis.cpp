#include "orbita/maps/axis.hpp"

namespace orbita::maps {

PlaneAxes plane_axes(Axis a) {
  switch (a) {
    case Axis::x:
      return {1, 2, 0};
    case Axis::y:
      return {0, 2, 1};
    case Axis::z:
      return {0, 1, 2};
  }
  return {0, 1, 2};
}

}  // namespace orbita::maps
