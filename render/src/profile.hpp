#pragma once
// Profiles of tube / 1D runs: density, pressure, x velocity and specific internal energy against x,
// particles as dots, with the exact Riemann solution as a line when the run is a Sod shock tube.
#include <optional>

#include "orbita/analysis/riemann.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/render/image.hpp"
#include "osmesa_context.hpp"

namespace orbita::render::detail {

// True when the snapshot's resolved scene has setup.type = "sod" (1D line or 3D tube).
bool is_shock_tube(const io::Snapshot& s);

// The Sod problem of the snapshot (setup.rho_left, P_left, rho_right, P_right, eos.gamma, with
// the setup's defaults when absent), or nothing when it is not a shock tube.
std::optional<analysis::ExactRiemann> shock_tube_exact(const io::Snapshot& s);

// Exact state at x and time t of the periodic Sod tube [-1, 1): the interface at x = 0 and its
// mirror at x = +-1 (right state on its left), valid until the two wave systems meet.
analysis::Primitive tube_exact(const analysis::ExactRiemann& ex,
                               const analysis::ExactRiemann& mirror, double x, double t);

// Draws the four panels (2 x 2, each panel_width x panel_height) into its own off-screen context.
class ProfilePlotter {
 public:
  ProfilePlotter(int panel_width, int panel_height);
  // Throws InputError when the snapshot has no gas or lacks Coordinates / Density.
  RgbImage draw(const io::Snapshot& s);

 private:
  OffscreenContext ctx_;
};

}  // namespace orbita::render::detail
