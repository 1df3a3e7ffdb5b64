#pragma once
// Particle lattices filling an axis-aligned region, for initial conditions.
//   cubic:        simple cubic (square in 2D, uniform in 1D)
//   close_packed: face-centred cubic in 3D, hexagonal in 2D (uniform in 1D); both tile a
//                 periodic box with an integer number of cells.
#include <array>
#include <vector>

namespace orbita::sph {

enum class LatticeType { cubic, close_packed };

struct LatticePoints {
  std::vector<double> x, y, z;
  std::size_t size() const { return x.size(); }
};

// Fills [lo, hi) (only the first `dim` axes; others are 0) with a lattice of about
// `n_target` points; the spacing is adjusted per axis so that the region is tiled exactly.
LatticePoints make_lattice(LatticeType type, int dim, const std::array<double, 3>& lo,
                           const std::array<double, 3>& hi, double n_target);

}  // namespace orbita::sph
