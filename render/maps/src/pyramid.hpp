#pragma once
// Levels of coarser pixels for column maps of particles much larger than a pixel, and their
// conservative refinement back onto the image.
#include <cstddef>
#include <vector>

#include "orbita/maps/plane_spec.hpp"

namespace orbita::maps::detail {

// Multi-resolution deposit. Level l has pixels 2^l times larger than the image's (same extent,
// nx / 2^l x ny / 2^l, so every coarse pixel is exactly 4^l image pixels). A particle with
// h > kPyramidHOverPixel image pixels goes to the finest level where h <= kPyramidHOverPixel
// coarse pixels (so h is 4..8 coarse pixels: the sampled branches of pixel_deposit.hpp), keeping
// its exact, mass-normalised deposit there. Work per particle is then bounded by ~(4 x 8 + 1)^2
// pixels whatever its size.
constexpr double kPyramidHOverPixel = 8.0;
constexpr int kMaxLevels = 12;

struct Pyramid {
  int levels = 1;  // level 0 = the image
  int nx[kMaxLevels], ny[kMaxLevels];
  std::size_t offset[kMaxLevels + 1];  // level l occupies [offset[l], offset[l+1])
};

// The levels for smoothing lengths `h` (only level 0, the image, unless `enabled`).
Pyramid make_pyramid(const PlaneSpec& s, const std::vector<double>& h, bool enabled);

// Level for smoothing length h (image pixel `pixel`).
inline int level_of(const Pyramid& py, double h, double pixel) {
  int l = 0;
  while (l + 1 < py.levels && h > kPyramidHOverPixel * pixel * double(1 << l)) ++l;
  return l;
}

// Adds to the fine level (2 cnx x 2 cny) the conservative prolongation of the coarse level
// (cnx x cny); `dx` is scratch (pyramid.cpp for the scheme).
void prolong_add(const double* coarse, int cnx, int cny, double* fine, std::vector<double>& dx);

}  // namespace orbita::maps::detail
