#pragma once
// Profiles of tube / 1D runs: density, pressure, x velocity and specific internal energy of the
// gas particles against x, with the exact Riemann solution (shock_tube.hpp) as a line when the run
// is a Sod shock tube. The data of the four panels; orbita::render draws them. Radial profiles of
// centred runs (radial_profile.hpp) fill the same panels.
#include <array>
#include <string>
#include <vector>

#include "orbita/io/snapshot.hpp"

namespace orbita::maps {

struct ProfilePanel {
  std::string title, y_label;                // "Density", "rho [M L^-3]"
  std::vector<double> x, y;                  // particles (empty: the snapshot lacks the dataset)
  std::vector<double> ex_x, ex_y;            // exact solution (empty unless one is known)
  std::string x_label = "x";                 // "x [L]"
  std::vector<double> mean_x{}, mean_y{};    // binned mean over the particles (empty: none)
  std::string exact_name = "exact Riemann";  // legend of the exact line
};

// Density, Pressure, Velocity (x component), Internal energy, in this order. Throws InputError
// when the snapshot has no gas or lacks Coordinates / Density.
std::array<ProfilePanel, 4> profile_panels(const io::Snapshot& s);

// The legend of the particle points and the binned mean of every profile picture.
inline constexpr const char* kParticlesLegend = "SPH particles";
inline constexpr const char* kMeanLegend = "binned mean";

}  // namespace orbita::maps
