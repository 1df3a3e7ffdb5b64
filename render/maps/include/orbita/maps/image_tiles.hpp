#pragma once
// Pictures put side by side into one frame (the face-on and edge-on panels of a galaxy frame).
#include <vector>

#include "orbita/maps/rgb_image.hpp"

namespace orbita::maps {

// The pictures left to right, top-aligned; throws InputError when there are none or their
// heights differ.
RgbImage side_by_side(const std::vector<RgbImage>& parts);

}  // namespace orbita::maps
