#include "orbita/maps/galaxy_maps.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/maps/column.hpp"
#include "orbita/maps/group_view.hpp"
#include "orbita/maps/surface_density.hpp"

namespace orbita::maps {
namespace {

// Radius about `c` holding `fraction` of the mass of group g (0 when g is empty).
double mass_radius(const io::ParticleGroup& g, const std::array<double, 3>& c, double fraction) {
  const io::Dataset* x = g.find("Coordinates");
  const io::Dataset* m = g.find("Masses");
  if (g.count == 0 || !x || x->values.size() != 3 * g.count) return 0;
  std::vector<std::pair<double, double>> rm(g.count);
  double total = 0;
  for (std::size_t i = 0; i < g.count; ++i) {
    const double dx = x->values[3 * i] - c[0], dy = x->values[3 * i + 1] - c[1],
                 dz = x->values[3 * i + 2] - c[2];
    const double mi = m && m->values.size() == g.count ? m->values[i] : 1.0;
    rm[i] = {std::sqrt(dx * dx + dy * dy + dz * dz), mi};
    total += mi;
  }
  std::sort(rm.begin(), rm.end());
  double acc = 0;
  for (const auto& [r, mi] : rm)
    if ((acc += mi) >= fraction * total) return r;
  return rm.back().first;
}

PlaneSpec square(double cu, double cv, double hw, int n) {
  PlaneSpec p;
  p.nx = p.ny = n;
  p.x0 = cu - hw, p.x1 = cu + hw, p.y0 = cv - hw, p.y1 = cv + hw;
  return p;
}

}  // namespace

PlaneSpec GalaxyView::face_on(int resolution) const {
  const auto& c = centre.position;
  return square(c[0], c[1], half_width, resolution);
}
PlaneSpec GalaxyView::edge_on(int resolution) const {
  const auto& c = centre.position;
  return square(c[0], c[2], half_width, resolution);
}

GalaxyView galaxy_view(const io::Snapshot& s) {
  GalaxyView v;
  v.centre = galaxy_centre(s);
  const auto& c = v.centre.position;
  double r = 1.3 * mass_radius(s.stars, c, 0.9);
  if (!(r > 0)) r = 2 * mass_radius(s.dark_matter, c, 0.5);
  if (!(r > 0)) r = 2 * mass_radius(s.gas, c, 0.5);
  v.half_width = r > 0 ? r : 1.0;
  return v;
}

std::vector<ComponentMaps> galaxy_maps(const io::Snapshot& s, const GalaxyView& view,
                                       int resolution, const ProjectedKernel& kernel,
                                       int neighbours) {
  std::vector<ComponentMaps> out;
  for (Component c : galaxy_components(s)) {
    const ParticleGroupView g = group_view(component_group(s, c), component_name(c));
    ComponentMaps cm;
    cm.component = c;
    if (c == Component::gas) {
      const SphSample face = gather(g, "Density", Axis::z), edge = gather(g, "Density", Axis::y);
      cm.face_on = column_map(face, view.face_on(resolution), kernel);
      cm.edge_on = column_map(edge, view.edge_on(resolution), kernel);
    } else {
      const std::vector<double> h = knn_smoothing_lengths(g, kernel.radius(), neighbours);
      cm.face_on =
          surface_density(collisionless_sample(g, h, Axis::z), view.face_on(resolution), kernel);
      cm.edge_on =
          surface_density(collisionless_sample(g, h, Axis::y), view.edge_on(resolution), kernel);
    }
    out.push_back(std::move(cm));
  }
  return out;
}

PanelScales component_scales(const ComponentMaps& m) {
  const double decades = m.component == Component::gas ? 3.5 : 4.0;
  auto scale = [decades](const Map2D& map) {
    std::vector<double> pos;
    for (double v : map.v)
      if (std::isfinite(v) && v > 0) pos.push_back(v);
    if (pos.empty()) return ColourScale{1e-4, 1, true};
    const double hi = *std::max_element(pos.begin(), pos.end());
    const auto k = std::ptrdiff_t(0.01 * double(pos.size() - 1));
    std::nth_element(pos.begin(), pos.begin() + k, pos.end());
    return ColourScale{std::max(hi * std::pow(10.0, -decades), 0.5 * pos[std::size_t(k)]), hi,
                       true};
  };
  return {scale(m.face_on), scale(m.edge_on)};
}

}  // namespace orbita::maps
