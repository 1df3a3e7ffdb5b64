#pragma once
// Squared distances between a point and a box and between two boxes (0 when they overlap), as
// the opening tests of the tree walk (tree_walk.cpp) and of the essential sets (essential.cpp)
// take them.
#include <algorithm>

namespace orbita::gravity::detail {

inline double point_box_dist2(const double* p, const double* lo, const double* hi) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({lo[a] - p[a], 0.0, p[a] - hi[a]});
    d2 += d * d;
  }
  return d2;
}

inline double box_box_dist2(const double* alo, const double* ahi, const double* blo,
                            const double* bhi) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({alo[k] - bhi[k], 0.0, blo[k] - ahi[k]});
    d2 += d * d;
  }
  return d2;
}

}  // namespace orbita::gravity::detail
