#pragma once
// The particle order that keeps each thread's writes to a 2D map local.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "orbita/maps/plane_spec.hpp"
#include "orbita/maps/sample.hpp"

namespace orbita::maps::detail {

// Particle indices ordered by the 64 x 64-pixel tile holding their centre (counting sort; off-image
// centres go to the nearest border tile). Consecutive particles then write to nearby pixels, so
// each thread's chunk stays in cache instead of scattering over the whole image; the sum is the
// same set of deposits, so this changes results only by the order of additions (rounding).
inline std::vector<std::size_t> tile_order(const SphSample& p, const PlaneSpec& s) {
  constexpr int kTile = 64;
  const int tx = (s.nx + kTile - 1) / kTile, ty = (s.ny + kTile - 1) / kTile;
  const double fx = s.nx / (s.x1 - s.x0) / kTile, fy = s.ny / (s.y1 - s.y0) / kTile;
  const std::size_t n = p.u.size();
  std::vector<int> key(n);
  std::vector<std::size_t> start(std::size_t(tx) * ty + 1, 0), order(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int a = int(std::clamp((p.u[j] - s.x0) * fx, 0.0, tx - 1.0));
    const int b = int(std::clamp((p.v[j] - s.y0) * fy, 0.0, ty - 1.0));
    key[j] = b * tx + a;
    ++start[key[j] + 1];
  }
  for (std::size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
  for (std::size_t j = 0; j < n; ++j) order[start[key[j]]++] = j;
  return order;
}

}  // namespace orbita::maps::detail
