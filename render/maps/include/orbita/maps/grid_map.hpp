#pragma once
// 3D grids: the SPH interpolant (sample.hpp) at the cell centres of a regular grid.
#include "orbita/kernels/kind.hpp"
#include "orbita/maps/grid3d.hpp"
#include "orbita/maps/sample.hpp"

namespace orbita::maps {

// 3D grid of cell centres over `g.n`, `g.lo`, `g.hi` (the values are overwritten), in (u, v, w)
// coordinates of the sample; with `shepard`, divided by sum_j (m_j / rho_j) W.
void grid_map(const SphSample& p, Grid3D& g, kernels::KernelKind kernel, bool shepard);

}  // namespace orbita::maps
