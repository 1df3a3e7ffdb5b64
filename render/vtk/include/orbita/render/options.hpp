#pragma once
// What `orbita render RUN_DIR [--field ..] [--mode ..] [--axis ..] [--resolution N] [--range lo:hi]
// [--log] [--cmap NAME] [--movie] [--vtk] [--map-data] [--orbit DEG] [--elevation DEG]` asks for:
// the map (maps::MapOptions, orbita/maps/options.hpp, with the parsers of its choices) and how it
// becomes pictures and files.
#include <optional>
#include <string>
#include <utility>

#include "orbita/maps/colour_map.hpp"
#include "orbita/maps/options.hpp"
#include "orbita/maps/rotation_curve.hpp"

namespace orbita::render {

struct RenderOptions : maps::MapOptions {
  std::optional<std::pair<double, double>> range;  // fixed colour range (code units); else auto
  bool log = false;                                // logarithmic colour scale
  maps::ColourMap cmap = maps::ColourMap::viridis;
  bool movie = false;  // also encode RUN_DIR/render/movie.mp4 (needs the ffmpeg tool)
  bool vtk = true;     // also write .vtu per snapshot, .pvd, orbits .vtp (--no-vtk: off)
  // Slice and column maps: also their numbers, maps/map_NNNN_FIELD_MODE.h5 and (with vtk) .vti
  // (--no-map-data: off).
  bool map_data = true;
  bool quiet = false;  // no progress line
  // 3D views (3d, volume): the camera turns by camera_orbit_deg around the view centre over the
  // frames of the run (frame k of n at camera_orbit_deg k / n; 0 = fixed camera; default one
  // full turn), camera_elevation_deg above the image plane.
  double camera_orbit_deg = 360;
  double camera_elevation_deg = 25;
  // Galaxy runs: the analytic rotation curves drawn beside the measured ones (rotation_curve.hpp;
  // empty: none).
  maps::AnalyticRotationProvider analytic_rotation;
};

// "lo:hi" with lo < hi (both finite; with --log both > 0 is checked by validate()).
std::pair<double, double> parse_range(const std::string& s);
// Checks the combination: the map's (maps::validate: resolution 8..8192, a field, grid side 0 or
// >= 2), then log range positive, finite orbit, elevation within +-89 degrees. Throws InputError.
void validate(const RenderOptions& o);

}  // namespace orbita::render
