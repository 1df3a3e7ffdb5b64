#pragma once
// Profiles of tube / 1D runs: density, pressure, x velocity and specific internal energy of the
// gas particles against x, with the exact Riemann solution (shock_tube.hpp) as a line when the run
// is a Sod shock tube. The data of the four panels; orbita::render draws them.
#include <array>
#include <string>
#include <vector>

#include "orbita/io/snapshot.hpp"

namespace orbita::maps {

struct ProfilePanel {
  std::string title, y_label;      // "Density", "rho"
  std::vector<double> x, y;        // particles (empty: the snapshot lacks the dataset)
  std::vector<double> ex_x, ex_y;  // exact solution (empty unless a shock tube)
};

// Density, Pressure, Velocity (x component), Internal energy, in this order. Throws InputError
// when the snapshot has no gas or lacks Coordinates / Density.
std::array<ProfilePanel, 4> profile_panels(const io::Snapshot& s);

}  // namespace orbita::maps
