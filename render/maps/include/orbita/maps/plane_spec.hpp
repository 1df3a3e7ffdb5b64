#pragma once
// The pixels a 2D map is made on.

namespace orbita::maps {

// Pixels of the image plane: nx x ny covering [x0, x1] x [y0, y1]; slice at depth w0.
struct PlaneSpec {
  int nx = 256, ny = 256;
  double x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  double w0 = 0;
};

}  // namespace orbita::maps
