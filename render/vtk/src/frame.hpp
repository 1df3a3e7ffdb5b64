#pragma once
// One picture: optional colour-mapped background map, orbit trails, bodies, time stamp, scale bar
// and colour bar, drawn with VTK into the off-screen context. World coordinates are the image
// plane in code units; the camera is orthographic and fits [x0, x1] x [y0, y1] exactly.
#include <array>
#include <string>
#include <vector>

#include "orbita/maps/colour_map.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/grid3d.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "osmesa_context.hpp"

namespace orbita::render::detail {

using Point2 = std::array<double, 2>;

struct FrameScene {
  double x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  const maps::RgbImage* background = nullptr;  // stretched over the extent; null = dark background
  std::vector<std::vector<Point2>> trails;     // one polyline per body
  std::vector<Point2> bodies;
  // Depth w of the trail points and bodies, used by 3D views (empty: drawn in the image plane).
  std::vector<std::vector<double>> trails_w;
  std::vector<double> bodies_w;
  std::string time_label;  // top-left
  std::string caption;     // top-right (empty: none)
  double scale_bar = 0;    // world length; 0 = none
  std::string scale_label;
  bool colour_bar = false;
  maps::ColourScale scale;
  maps::ColourMap cmap = maps::ColourMap::viridis;
  std::string colour_title;
  // 3D view instead of the image plane: particles (u, v, w) coloured by `cloud_values` seen by a
  // perspective camera at `azimuth`/`elevation` degrees around the extent's centre at depth w0.
  const std::vector<std::array<double, 3>>* cloud = nullptr;
  const std::vector<double>* cloud_values = nullptr;
  double azimuth = 0, elevation = 25, w0 = 0;
  // 3D view of a grid instead: emission-absorption ray casting of `volume` (cell values through
  // `scale`, colours from `cmap`, opacity rising with the scaled value), same camera as `cloud`.
  const maps::Grid3D* volume = nullptr;
  bool three_d() const { return cloud || volume; }
};

maps::RgbImage draw_frame(OffscreenContext& ctx, const FrameScene& s);

// A "nice" scale-bar length (1, 2 or 5 x 10^k) close to a fifth of `width`, and its label in
// `unit` (e.g. "AU").
std::pair<double, std::string> nice_scale_bar(double width, double length_per_code,
                                              const std::string& unit);

}  // namespace orbita::render::detail
