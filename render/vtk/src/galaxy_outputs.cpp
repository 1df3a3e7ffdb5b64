// Galaxy pictures (galaxy_outputs.hpp): maps from orbita::maps drawn by the FrameRenderers.
#include "galaxy_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orbita/maps/composite.hpp"
#include "orbita/maps/image_tiles.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/render/image.hpp"

namespace orbita::render::detail {
namespace fs = std::filesystem;

namespace {

constexpr int kPlotWidth = 800, kPlotHeight = 500;

int side_panel(int resolution) {
  return 2 * std::max(48, resolution / 8);
}

maps::ColourMap cmap_of(maps::Component c) {
  switch (c) {
    case maps::Component::gas:
      return maps::ColourMap::nebula;
    case maps::Component::stars:
      return maps::ColourMap::stellar;
    default:
      return maps::ColourMap::viridis;
  }
}

// Colours (chart palette indices, plot.hpp) of the measured and analytic curves by name.
int curve_colour(const std::string& name) {
  if (name == "stars" || name == "disc" || name == "disk") return 1;
  if (name == "gas") return 0;
  if (name == "dark matter" || name == "halo") return 2;
  if (name == "point masses") return 3;
  if (name == "bulge") return 5;
  if (name == "total") return 7;
  return 6;
}

}  // namespace

GalaxyOutputs::GalaxyOutputs(const fs::path& dir, int resolution,
                             maps::AnalyticRotationProvider analytic)
    : dir_(dir),
      resolution_(resolution),
      analytic_(std::move(analytic)),
      panel_(resolution + side_panel(resolution), resolution),
      square_(resolution, resolution),
      plots_(kPlotWidth, kPlotHeight) {}

FrameInfo GalaxyOutputs::info(const io::Snapshot& s, bool face_on,
                              const std::string& caption) const {
  const maps::PlaneSpec p = face_on ? view_->face_on(resolution_) : view_->edge_on(resolution_);
  FrameInfo f;
  f.time = s.time;
  f.units = s.units;
  f.axis = face_on ? maps::Axis::z : maps::Axis::y;
  f.x0 = p.x0, f.x1 = p.x1, f.y0 = p.y0, f.y1 = p.y1;
  f.caption = caption;
  return f;
}

void GalaxyOutputs::save(const maps::RgbImage& img, const std::string& name,
                         std::vector<fs::path>& written, std::vector<fs::path>* movie) {
  const fs::path p = dir_ / name;
  write_png(p, img);
  written.push_back(p);
  if (movie) movie->push_back(p);
}

// [face-on | bar | edge-on | bar].
maps::RgbImage GalaxyOutputs::component_frame(const maps::ComponentMaps& m, const io::Snapshot& s) {
  const maps::PanelScales& sc = scales_.at(m.component);
  const maps::ColourMap cmap = cmap_of(m.component);
  const std::string name = maps::component_title(m.component);
  const std::string title = name + " surface density [" + s.units.label({-2, 1, 0}) + "]";
  return maps::side_by_side({panel_.map(m.face_on, sc.face_on, cmap, title, nullptr, {},
                                        info(s, true, name + ", face-on")),
                             panel_.map(m.edge_on, sc.edge_on, cmap, title, nullptr, {},
                                        info(s, false, name + ", edge-on"))});
}

maps::RgbImage GalaxyOutputs::composite_frame(const std::vector<maps::ComponentMaps>& all,
                                              const io::Snapshot& s) {
  maps::CompositeLayer gas[2], stars[2];
  for (const maps::ComponentMaps& m : all) {
    if (m.component == maps::Component::dark_matter) continue;
    maps::CompositeLayer* layer = m.component == maps::Component::gas ? gas : stars;
    for (int k = 0; k < 2; ++k) {
      layer[k].map = k == 0 ? &m.face_on : &m.edge_on;
      layer[k].scale = k == 0 ? scales_.at(m.component).face_on : scales_.at(m.component).edge_on;
      layer[k].cmap = cmap_of(m.component);
    }
  }
  const std::string what = gas[0].map && stars[0].map ? "Gas + stars"
                           : gas[0].map               ? "Gas"
                                                      : "Stars";
  return maps::side_by_side(
      {square_.picture(maps::composite(gas[0], stars[0]), info(s, true, what + ", face-on")),
       square_.picture(maps::composite(gas[1], stars[1]), info(s, false, what + ", edge-on"))});
}

maps::RgbImage GalaxyOutputs::rotation_plot(const io::Snapshot& s) {
  maps::RotationCurveOptions o;
  o.r_max = view_->half_width;
  const maps::RotationCurve rc = maps::rotation_curve(s, o, analytic_);
  PlotSpec spec;
  char t[160];
  std::snprintf(t, sizeof t, "Rotation curve, t = %.4g %s (centre: %s)",
                s.units.display_time(s.time), s.units.display_time_label.c_str(),
                rc.centre.method.c_str());
  spec.title = t;
  spec.x_label = "r [" + s.units.length_label + "]";
  // Physical units show speeds in km/s; code units in their own.
  const bool kms = s.units.name != "code";
  const double f = kms ? s.units.to_cgs(dim::velocity) / kKmS : 1.0;
  spec.y_label = "v_c = sqrt(G M(<r) / r) [" +
                 (kms ? std::string("km/s") : s.units.label(dim::velocity)) + "]";
  spec.show_legend = true;
  auto scaled = [f](std::vector<double> v) {
    for (double& x : v) x *= f;
    return v;
  };
  for (const auto& c : rc.measured)
    spec.series.push_back({c.name, rc.R, scaled(c.v), curve_colour(c.name)});
  for (const auto& a : rc.analytic)
    spec.series.push_back({a.name + " (analytic)", rc.R, scaled(a.v), curve_colour(a.name), true});
  // Head room for the legend (top right) above the curves.
  double v_max = 0;
  for (const Series& c : spec.series)
    for (double v : c.y)
      if (std::isfinite(v)) v_max = std::max(v_max, v);
  if (v_max > 0) spec.y_range = std::make_pair(0.0, 1.3 * v_max);
  return plots_.plot(spec);
}

void GalaxyOutputs::draw(const io::Snapshot& s, const std::string& label,
                         std::vector<fs::path>& written) {
  if (!view_) view_ = maps::galaxy_view(s);
  if (!kernel_) kernel_.emplace(maps::snapshot_kernel(s));
  const std::vector<maps::ComponentMaps> all = maps::galaxy_maps(s, *view_, resolution_, *kernel_);
  bool luminous = false;
  for (const maps::ComponentMaps& m : all) {
    if (!scales_.count(m.component)) scales_[m.component] = maps::component_scales(m);
    luminous |= m.component != maps::Component::dark_matter;
    std::vector<fs::path>* movie =
        m.component == maps::Component::dark_matter ? &fallback_ : nullptr;
    save(component_frame(m, s),
         std::string("galaxy_") + maps::component_name(m.component) + "_" + label + ".png", written,
         movie);
  }
  if (luminous)
    save(composite_frame(all, s), "galaxy_composite_" + label + ".png", written, &composites_);
  save(rotation_plot(s), "rotation_curve_" + label + ".png", written, nullptr);
}

}  // namespace orbita::render::detail
