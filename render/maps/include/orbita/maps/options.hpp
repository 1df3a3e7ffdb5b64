#pragma once
// What a map of `orbita render RUN_DIR [--field ..] [--mode ..] [--axis ..] [--resolution N]
// [--shepard] [--weight ..] [--grid-side N]` asks for. Strings from the command line are turned
// into the enums below by the parse_* functions, which throw InputError naming the valid choices.
// The picture options (colour range and map, movie, VTK files, camera) extend MapOptions in
// orbita/render/options.hpp.
#include <string>

#include "orbita/maps/axis.hpp"
#include "orbita/maps/colour_map.hpp"

namespace orbita::maps {

// How gas is mapped onto pixels.
enum class Mode {
  slice,   // cross-section through the centre plane: SPH interpolant of the field
  column,  // line-of-sight integral (column density, or column-weighted field)
  grid,    // 3D grid (.vti) of the interpolated field, plus its central slice as PNG
  view3d,  // perspective view of the particles with an orbiting camera
  volume,  // kernel-smoothed volume rendering (CPU ray casting) of the interpolated 3D grid
  profile  // only profile_NNNN.png: rho, P, v_x, u against x (exact Riemann line for Sod runs);
           // Sod runs (setup.type = "sod") get these profiles in every mode
};
// Line-of-sight weighting of a column projection (SPLASH's and yt's weighted projections):
//   mass    : Density -> Sigma = \int rho dw; field A -> <A>_m = \int rho A dw / \int rho dw
//             = sum m A Y / sum m Y (each unit of mass counts once);
//   density : Density -> <rho>_m = \int rho^2 dw / \int rho dw = sum m rho Y / sum m Y (the mean
//             density the mass along the line of sight sits at); field A -> <A>_rho =
//             \int rho^2 A dw / \int rho^2 dw = sum m rho A Y / sum m rho Y (dense gas dominates).
enum class ProjectionWeight { mass, density };

struct MapOptions {
  std::string field = "Density";  // gas dataset to map ("Density", "Pressure", ...)
  Mode mode = Mode::column;
  Axis axis = Axis::z;
  int resolution = 512;                              // pixels along the longer image side
  bool shepard = false;                              // Shepard-normalised interpolation
  ProjectionWeight weight = ProjectionWeight::mass;  // column mode: line-of-sight weighting
  // Side of the 3D grid (grid and volume modes) along the image plane; its depth follows the gas
  // extent. 0 = automatic: min(resolution, 256) for grid, 128 for volume. No fixed cap: a grid
  // that needs more than half of the machine's memory is refused naming --grid-side.
  int grid_side = 0;
};

// "slice" | "column" | "grid" | "3d" | "volume" | "profile"
Mode parse_mode(const std::string& s);
Axis parse_axis(const std::string& s);  // "x" | "y" | "z"
// "viridis" | "inferno" | "magma" | "diverging" | "nebula" | "stellar"
ColourMap parse_colour_map(const std::string& s);
ProjectionWeight parse_weight(const std::string& s);  // "mass" | "density"
// Checks resolution 8..8192, a field name, grid side 0 or >= 2. Throws InputError.
void validate(const MapOptions& o);

std::string to_string(Mode m);
std::string to_string(Axis a);
std::string to_string(ColourMap c);

}  // namespace orbita::maps
