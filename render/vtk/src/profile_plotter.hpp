#pragma once
// Profile pictures, four panels drawn with VTK's 2D charts: of tube / 1D runs, maps::profile_panels
// (density, pressure, x velocity, specific internal energy against x; particles as dots, the exact
// Riemann solution as a line for Sod runs), and of centred runs maps::radial_profile (density,
// radial velocity, pressure, entropy against radius; also the binned mean, and the analytic
// solution where there is one).
#include <array>
#include <string>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/profile.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "osmesa_context.hpp"

namespace orbita::render::detail {

// Draws the four panels (2 x 2, each panel_width x panel_height) into its own off-screen context.
class ProfilePlotter {
 public:
  ProfilePlotter(int panel_width, int panel_height);
  // The panels in reading order (top left, top right, bottom left, bottom right), each titled
  // with `time_label`; empty panels stay white.
  maps::RgbImage draw(const std::array<maps::ProfilePanel, 4>& panels,
                      const std::string& time_label);
  // maps::profile_panels(s). Throws InputError when the snapshot has no gas or lacks Coordinates /
  // Density.
  maps::RgbImage draw(const io::Snapshot& s);

 private:
  OffscreenContext ctx_;
};

// "t = 0.1 code time": the snapshot's time in its display unit.
std::string time_label(const io::Snapshot& s);

}  // namespace orbita::render::detail
