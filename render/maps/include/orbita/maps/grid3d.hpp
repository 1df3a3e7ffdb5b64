#pragma once
// A scalar field on a regular 3D grid of cells (what the 3D interpolator produces).
#include <array>
#include <cstddef>
#include <vector>

namespace orbita::maps {

// n[0] x n[1] x n[2] cells covering [lo, hi]; value of cell (i, j, k) at v[(k * n1 + j) * n0 + i].
struct Grid3D {
  std::array<int, 3> n{0, 0, 0};
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::vector<double> v;

  double spacing(int d) const { return (hi[d] - lo[d]) / n[d]; }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * n[1] + j) * std::size_t(n[0]) + i;
  }
};

}  // namespace orbita::maps
