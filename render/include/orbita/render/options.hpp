#pragma once
// What `orbita render RUN_DIR [--field ..] [--mode ..] [--axis ..] [--resolution N] [--range lo:hi]
// [--log] [--cmap NAME] [--movie] [--vtk]` asks for. Strings from the command line are turned into
// the enums below by the parse_* functions, which throw InputError naming the valid choices.
#include <optional>
#include <string>
#include <utility>

namespace orbita::render {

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
// Line of sight: z looks at the (x, y) plane, y at (x, z), x at (y, z).
enum class Axis { x, y, z };
enum class Colormap { viridis, inferno, magma, diverging };
// Line-of-sight weighting of a column projection (SPLASH's and yt's weighted projections):
//   mass    : Density -> Sigma = \int rho dw; field A -> <A>_m = \int rho A dw / \int rho dw
//             = sum m A Y / sum m Y (each unit of mass counts once);
//   density : Density -> <rho>_m = \int rho^2 dw / \int rho dw = sum m rho Y / sum m Y (the mean
//             density the mass along the line of sight sits at); field A -> <A>_rho =
//             \int rho^2 A dw / \int rho^2 dw = sum m rho A Y / sum m rho Y (dense gas dominates).
enum class ProjectionWeight { mass, density };

struct RenderOptions {
  std::string field = "Density";  // gas dataset to map ("Density", "Pressure", ...)
  Mode mode = Mode::column;
  Axis axis = Axis::z;
  int resolution = 512;                            // pixels along the longer image side
  std::optional<std::pair<double, double>> range;  // fixed colour range (code units); else auto
  bool log = false;                                // logarithmic colour scale
  Colormap cmap = Colormap::viridis;
  bool movie = false;    // also encode RUN_DIR/render/movie.mp4 (needs the ffmpeg tool)
  bool vtk = true;       // also write .vtu per snapshot, .pvd, orbits .vtp (--no-vtk: off)
  bool shepard = false;  // Shepard-normalised interpolation (divides by sum of m/rho W)
  ProjectionWeight weight = ProjectionWeight::mass;  // column mode: line-of-sight weighting
  bool quiet = false;                                // no progress line
  // Side of the 3D grid (grid and volume modes) along the image plane; its depth follows the gas
  // extent. 0 = automatic: min(resolution, 256) for grid, 128 for volume. No fixed cap: a grid
  // that needs more than half of the machine's memory is refused naming --grid-side.
  int grid_side = 0;
  // 3D views (3d, volume): the camera turns by camera_orbit_deg around the view centre over the
  // frames of the run (frame k of n at camera_orbit_deg k / n; 0 = fixed camera; default one
  // full turn), camera_elevation_deg above the image plane.
  double camera_orbit_deg = 360;
  double camera_elevation_deg = 25;
};

// "slice" | "column" | "grid" | "3d" | "volume" | "profile"
Mode parse_mode(const std::string& s);
Axis parse_axis(const std::string& s);          // "x" | "y" | "z"
Colormap parse_colormap(const std::string& s);  // "viridis" | "inferno" | "magma" | "diverging"
ProjectionWeight parse_weight(const std::string& s);  // "mass" | "density"
// "lo:hi" with lo < hi (both finite; with --log both > 0 is checked by validate()).
std::pair<double, double> parse_range(const std::string& s);
// Checks the combination (resolution 8..8192, log range positive, grid side 0 or >= 2, finite
// orbit, elevation within +-89 degrees). Throws InputError.
void validate(const RenderOptions& o);

std::string to_string(Mode m);
std::string to_string(Axis a);
std::string to_string(Colormap c);

}  // namespace orbita::render
