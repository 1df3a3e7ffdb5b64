#pragma once
// Profile pictures of tube / 1D runs: the four panels of maps::profile_panels (density, pressure,
// x velocity, specific internal energy against x; particles as dots, the exact Riemann solution
// as a line for Sod runs), drawn with VTK's 2D charts.
#include "orbita/io/snapshot.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "osmesa_context.hpp"

namespace orbita::render::detail {

// Draws the four panels (2 x 2, each panel_width x panel_height) into its own off-screen context.
class ProfilePlotter {
 public:
  ProfilePlotter(int panel_width, int panel_height);
  // Throws InputError when the snapshot has no gas or lacks Coordinates / Density.
  maps::RgbImage draw(const io::Snapshot& s);

 private:
  OffscreenContext ctx_;
};

}  // namespace orbita::render::detail
