#pragma once
// A scalar field on a pixel grid: what the 2D interpolators produce.
#include <cstddef>
#include <vector>

namespace orbita::maps {

// A scalar field on nx x ny pixels covering [x0, x1] x [y0, y1] of the image plane (code units).
// Pixel (i, j) covers [x0 + i dx, x0 + (i+1) dx] x [y0 + j dy, ...]; value at v[j * nx + i], so
// row j = 0 is the bottom of the picture.
struct Map2D {
  int nx = 0, ny = 0;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  std::vector<double> v;

  double dx() const { return (x1 - x0) / nx; }
  double dy() const { return (y1 - y0) / ny; }
  double& at(int i, int j) { return v[std::size_t(j) * nx + i]; }
  double at(int i, int j) const { return v[std::size_t(j) * nx + i]; }
  // Sum of value x pixel area (for a column density: the mass in the image).
  double integral() const;
};

}  // namespace orbita::maps
