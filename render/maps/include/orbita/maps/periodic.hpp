#pragma once
// Periodic images for maps of periodic boxes. A particle whose kernel support (radius R h) crosses
// a periodic face also contributes on the other side of the box; without its images a map of a
// uniform periodic box fades to ~1/2 at the faces (1/4 at the edges). Adding the translated
// copies r_j + s L (s in {-1, 0, 1} per periodic axis, only where the support crosses the face)
// makes the SPH sums the minimum-image sums of the simulation.
#include <array>
#include <cstddef>

#include "orbita/maps/sample.hpp"

namespace orbita::maps {

// The simulation box in the sample's (u, v, w) coordinates (see gather()).
struct PeriodicBox {
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
};

// Which sample axes get images: a column projection integrates along w over the whole line of
// sight, so images along w would count mass twice (use images_w = false); slices and 3D grids
// evaluate points inside the box and need them on every periodic axis.
// Appends the images of every particle within support_radius x h_j of a periodic face to `p`
// (all arrays, including rho and a when present). Returns the number of images added. Throws
// InputError for a periodic axis with hi <= lo.
std::size_t add_periodic_images(SphSample& p, const PeriodicBox& box, double support_radius,
                                bool images_w);

}  // namespace orbita::maps
