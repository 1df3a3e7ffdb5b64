#include "orbita/render/frames.hpp"

#include <cstdio>

#include "chart.hpp"
#include "frame.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/maps/axis.hpp"

namespace orbita::render {

struct FrameRenderer::Impl {
  detail::OffscreenContext ctx;
  Impl(int w, int h) : ctx(w, h) {}
};

FrameRenderer::FrameRenderer(int width, int height)
    : impl_(std::make_unique<Impl>(width, height)) {}
FrameRenderer::~FrameRenderer() = default;

namespace {

// Bodies, trails, time stamp and scale bar: the part every frame shares.
detail::FrameScene base_scene(const ParticleGroupView* points, const io::Timeseries& ts,
                              const FrameInfo& info) {
  detail::FrameScene s;
  s.x0 = info.x0, s.x1 = info.x1, s.y0 = info.y0, s.y1 = info.y1;
  const maps::PlaneAxes ax = maps::plane_axes(info.axis);
  if (points) {
    const FieldView* c = points->find("Coordinates");
    if (!c || c->components != 3) throw InputError("render: point masses have no Coordinates");
    for (std::size_t i = 0; i < points->count; ++i) {
      s.bodies.push_back({c->at(i, ax.u), c->at(i, ax.v)});
      s.bodies_w.push_back(c->at(i, ax.w));
    }
    // Trails: every orbit row up to the frame's time (times equal to within rounding count).
    const double t_tol = 1e-12 * std::max(1.0, std::abs(info.time));
    s.trails.assign(ts.body_names.size(), {});
    s.trails_w.assign(ts.body_names.size(), {});
    for (std::size_t r = 0; r < ts.position.size() && r < ts.orbit_time.size(); ++r) {
      if (ts.orbit_time[r] > info.time + t_tol) break;
      for (std::size_t b = 0; b < ts.position[r].size() && b < s.trails.size(); ++b) {
        s.trails[b].push_back({ts.position[r][b][ax.u], ts.position[r][b][ax.v]});
        s.trails_w[b].push_back(ts.position[r][b][ax.w]);
      }
    }
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, "t = %.4g %s", info.units.display_time(info.time),
                info.units.display_time_label.c_str());
  s.time_label = buf;
  auto [len, label] = detail::nice_scale_bar(info.x1 - info.x0, 1.0, info.units.length_label);
  s.scale_bar = len;
  s.scale_label = label;
  s.caption = info.caption;
  return s;
}

}  // namespace

maps::RgbImage FrameRenderer::orbits(const ParticleGroupView& points, const io::Timeseries& ts,
                                     const FrameInfo& info) {
  detail::FrameScene s = base_scene(&points, ts, info);
  return detail::draw_frame(impl_->ctx, s);
}

maps::RgbImage FrameRenderer::map(const maps::Map2D& m, const maps::ColourScale& scale,
                                  maps::ColourMap cmap, const std::string& title,
                                  const ParticleGroupView* points, const io::Timeseries& ts,
                                  const FrameInfo& info) {
  FrameInfo fi = info;
  fi.x0 = m.x0, fi.x1 = m.x1, fi.y0 = m.y0, fi.y1 = m.y1;
  detail::FrameScene s = base_scene(points, ts, fi);
  const maps::RgbImage background = maps::colourise(m, scale, cmap);
  s.background = &background;
  s.colour_bar = true;
  s.scale = scale;
  s.cmap = cmap;
  s.colour_title = title;
  return detail::draw_frame(impl_->ctx, s);
}

maps::RgbImage FrameRenderer::picture(const maps::RgbImage& background, const FrameInfo& info) {
  detail::FrameScene s = base_scene(nullptr, {}, info);
  s.background = &background;
  return detail::draw_frame(impl_->ctx, s);
}

namespace {
// Camera and colour bar of the 3D views (point sprites and volume).
void set_3d_view(detail::FrameScene& s, const Camera3D& camera, const maps::ColourScale& scale,
                 maps::ColourMap cmap, const std::string& title) {
  s.w0 = camera.w0;
  s.azimuth = camera.azimuth_deg;
  s.elevation = camera.elevation_deg;
  s.colour_bar = true;
  s.scale = scale;
  s.cmap = cmap;
  s.colour_title = title;
}
}  // namespace

maps::RgbImage FrameRenderer::particles3d(const std::vector<std::array<double, 3>>& uvw,
                                          const std::vector<double>& values,
                                          const maps::ColourScale& scale, maps::ColourMap cmap,
                                          const std::string& title, const FrameInfo& info,
                                          const Camera3D& camera, const ParticleGroupView* points,
                                          const io::Timeseries& ts) {
  if (values.size() != uvw.size()) throw InputError("render: one value per particle needed");
  detail::FrameScene s = base_scene(points, ts, info);
  s.cloud = &uvw;
  s.cloud_values = &values;
  set_3d_view(s, camera, scale, cmap, title);
  return detail::draw_frame(impl_->ctx, s);
}

maps::RgbImage FrameRenderer::volume(const maps::Grid3D& grid, const maps::ColourScale& scale,
                                     maps::ColourMap cmap, const std::string& title,
                                     const FrameInfo& info, const Camera3D& camera,
                                     const ParticleGroupView* points, const io::Timeseries& ts) {
  if (grid.v.size() != std::size_t(grid.n[0]) * grid.n[1] * grid.n[2] || grid.v.empty())
    throw InputError("render: volume grid has no or the wrong number of values");
  detail::FrameScene s = base_scene(points, ts, info);
  s.volume = &grid;
  set_3d_view(s, camera, scale, cmap, title);
  return detail::draw_frame(impl_->ctx, s);
}

maps::RgbImage FrameRenderer::plot(const PlotSpec& spec) {
  return detail::draw_plot(impl_->ctx, spec);
}

}  // namespace orbita::render
