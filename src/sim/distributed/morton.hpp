#pragma once
// Morton (Z-order) keys of positions in a frame: the key interleaves the bits of each axis's
// cell index, so that sorting by key orders particles along a space-filling curve and any range
// of keys is a union of aligned cubes (the domain decomposition's pieces, decomposition.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace orbita::sim::dist {

struct MortonFrame {
  std::array<double, 3> lo{0, 0, 0}, span{1, 1, 1};
  int dim = 3;
  int bits() const { return 63 / dim; }  // per axis: 21 in 3D, 31 in 2D, 63 in 1D
  int total_bits() const { return bits() * dim; }

  std::uint64_t key(double x, double y, double z) const {
    const double p[3] = {x, y, z};
    const double cells = std::ldexp(1.0, bits());
    std::uint64_t c[3] = {0, 0, 0};
    for (int a = 0; a < dim; ++a) {
      const double f = (p[a] - lo[a]) / span[a] * cells;
      c[a] = static_cast<std::uint64_t>(std::clamp(f, 0.0, cells - 1.0));
    }
    std::uint64_t k = 0;
    for (int b = bits() - 1; b >= 0; --b)
      for (int a = 0; a < dim; ++a) k = (k << 1) | ((c[a] >> b) & 1u);
    return k;
  }
  // The key's leading `level * dim` bits: its cell among 2^(level dim) at that level.
  std::uint64_t cell(std::uint64_t key, int level) const {
    return key >> (total_bits() - level * dim);
  }
};

}  // namespace orbita::sim::dist
