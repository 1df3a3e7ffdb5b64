#pragma once
// SPH interpolation of gas particles onto pixels and cells, each particle with its own smoothing
// length h_j and the run's kernel W (Monaghan 1992, ARA&A 30, 543; Price 2007, PASA 24, 159):
//   A(r) = sum_j (m_j / rho_j) A_j W(|r - r_j|, h_j)          (slice, 3D grid)
//   rho(r) = sum_j m_j W(|r - r_j|, h_j)                      (field "Density": no rho_j needed)
//   Shepard-normalised: A(r) / sum_j (m_j / rho_j) W(|r - r_j|, h_j)
// Column projections integrate along the line of sight w (column.hpp). Slices (slice.hpp) and
// grids (grid_map.hpp) sample the interpolant at pixel/cell centres. All maps are OpenMP threaded
// over particles, each thread writing its own image, the images summed at the end.
//
// This header: the particle arrays every interpolator reads.
#include <string>
#include <vector>

#include "orbita/core/field.hpp"
#include "orbita/maps/axis.hpp"

namespace orbita::maps {

// The arrays the interpolators need, in image-plane coordinates (u, v) and depth w.
struct SphSample {
  std::vector<double> u, v, w, m, h, rho, a;  // a: the mapped field (empty for "Density")
  bool density = true;                        // mapping "Density" itself
  std::string field, units_hint;
};

// Gathers gas particles for mapping `field` along `axis`. `field` is a scalar dataset name, or a
// vector one with ".x", ".y", ".z" or ".norm" ("Velocities.norm"). Needs Coordinates, Masses and
// SmoothingLength, and Density unless the field is Density. Throws InputError naming what is
// missing or the available fields.
SphSample gather(const ParticleGroupView& gas, const std::string& field, Axis axis);

}  // namespace orbita::maps
