#pragma once
// Cross-section slices: the SPH interpolant (sample.hpp) at the pixel centres of the plane w = w0.
#include "orbita/kernels/kind.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/plane_spec.hpp"
#include "orbita/maps/sample.hpp"

namespace orbita::maps {

// Cross-section at depth s.w0; with `shepard`, divided by sum_j (m_j / rho_j) W.
Map2D slice_map(const SphSample& p, const PlaneSpec& s, kernels::KernelKind kernel, bool shepard);

}  // namespace orbita::maps
