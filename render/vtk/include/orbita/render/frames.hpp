#pragma once
// Pictures of one snapshot, drawn off-screen (OSMesa, no X server). A FrameRenderer owns one
// OpenGL context and is reused for every frame of a run; use it from one thread.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/field.hpp"
#include "orbita/core/units.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/axis.hpp"
#include "orbita/maps/colour_map.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/grid3d.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "orbita/render/plot.hpp"

namespace orbita::render {

// What every frame shows besides its content: the view and the labels.
struct FrameInfo {
  double time = 0;  // code units; shown as units.display_time(time) display_time_label
  UnitSystem units;
  maps::Axis axis = maps::Axis::z;
  double x0 = -1, x1 = 1, y0 = -1, y1 = 1;  // image-plane extent (code units)
  std::string caption;                      // top right (e.g. "Stars, face-on"); empty: none
};

// Perspective camera of 3D views: looking at the centre of the frame's extent at depth w0, from
// elevation_deg above the image plane, turned by azimuth_deg about the image's vertical axis.
struct Camera3D {
  double w0 = 0;
  double azimuth_deg = 0, elevation_deg = 25;
};

class FrameRenderer {
 public:
  FrameRenderer(int width, int height);  // throws RunError when no OpenGL context can be made
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Point masses as dots over a dark background, trails from the orbit rows with time <= info.time,
  // time stamp and scale bar. `points` needs "Coordinates"; `ts` may have no orbits.
  maps::RgbImage orbits(const ParticleGroupView& points, const io::Timeseries& ts,
                        const FrameInfo& info);

  // A colour-mapped map (its own extent is the frame's) with colour bar titled `title`, and the
  // point masses and trails drawn over it when `points` is not null.
  maps::RgbImage map(const maps::Map2D& m, const maps::ColourScale& scale, maps::ColourMap cmap,
                     const std::string& title, const ParticleGroupView* points,
                     const io::Timeseries& ts, const FrameInfo& info);

  // A picture already coloured (e.g. maps::composite) over the frame's extent, with time stamp,
  // scale bar and caption, no colour bar.
  maps::RgbImage picture(const maps::RgbImage& background, const FrameInfo& info);

  // Perspective view of particles (u, v, w) coloured by `values`, with colour bar; the point
  // masses (when `points` is not null) as dots and their trails up to info.time in 3D.
  maps::RgbImage particles3d(const std::vector<std::array<double, 3>>& uvw,
                             const std::vector<double>& values, const maps::ColourScale& scale,
                             maps::ColourMap cmap, const std::string& title, const FrameInfo& info,
                             const Camera3D& camera, const ParticleGroupView* points = nullptr,
                             const io::Timeseries& ts = {});

  // Volume rendering of a 3D grid in (u, v, w) (CPU ray casting, emission-absorption; colour and
  // opacity from the scaled cell values), point masses and trails as in particles3d.
  maps::RgbImage volume(const maps::Grid3D& grid, const maps::ColourScale& scale,
                        maps::ColourMap cmap, const std::string& title, const FrameInfo& info,
                        const Camera3D& camera, const ParticleGroupView* points = nullptr,
                        const io::Timeseries& ts = {});

  // A line chart of the series (white background).
  maps::RgbImage plot(const PlotSpec& spec);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orbita::render
