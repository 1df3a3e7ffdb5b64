#pragma once
// Surface density maps of collisionless particles with the gas machinery: each particle a
// kernel of its k-nearest-neighbour smoothing length (knn_smoothing.hpp) projected along the
// line of sight with the exact pixel integrals of column.hpp,
//   Sigma(x, y) = sum_j m_j / h_j^2 Y(s_j / h_j),
// so the map's integral is the mass inside the image to rounding error.
#include <vector>

#include "orbita/core/field.hpp"
#include "orbita/maps/axis.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/plane_spec.hpp"
#include "orbita/maps/projected_kernel.hpp"
#include "orbita/maps/sample.hpp"

namespace orbita::maps {

// The particles of `g` (Coordinates, Masses) along `axis` with smoothing lengths `h` (one per
// particle). Throws InputError when a field is missing or h has the wrong size.
SphSample collisionless_sample(const ParticleGroupView& g, const std::vector<double>& h, Axis axis);

// Sigma of a sample on the pixels of `plane`.
Map2D surface_density(const SphSample& p, const PlaneSpec& plane, const ProjectedKernel& k);

}  // namespace orbita::maps
