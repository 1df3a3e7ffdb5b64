#pragma once
// Axis-aligned boxes in the image plane: the view of a run.

namespace orbita::maps {

struct Extent {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool set = false;  // false until the first include()
  bool empty() const { return !(x1 > x0 && y1 > y0); }
  void include(double x, double y);
  // Grows by `frac` of its size on each side and to a square (the frame aspect).
  Extent padded_square(double frac) const;
};

}  // namespace orbita::maps
