#include "snapshot_view.hpp"

#include <algorithm>
#include <limits>

namespace orbita::render::detail {

ParticleGroupView group_view(const io::ParticleGroup& g, const std::string& kind) {
  ParticleGroupView v;
  v.kind = kind;
  v.count = g.count;
  v.ids = g.ids.size() == g.count && g.count > 0 ? g.ids.data() : nullptr;
  for (const io::Dataset& d : g.fields) {
    if (d.values.size() != g.count * std::size_t(d.components) || d.components < 1 ||
        d.components > 3)
      continue;
    FieldView f;
    f.info = d.info;
    f.components = d.components;
    f.stride = std::size_t(d.components);
    for (int c = 0; c < d.components; ++c) f.data[c] = d.values.data() + c;
    v.fields.push_back(std::move(f));
  }
  return v;
}

PlaneAxes plane_axes(Axis a) {
  switch (a) {
    case Axis::x:
      return {1, 2, 0};
    case Axis::y:
      return {0, 2, 1};
    case Axis::z:
      return {0, 1, 2};
  }
  return {0, 1, 2};
}

void Extent::include(double x, double y) {
  if (!set) {
    x0 = x1 = x;
    y0 = y1 = y;
    set = true;
  }
  x0 = std::min(x0, x);
  x1 = std::max(x1, x);
  y0 = std::min(y0, y);
  y1 = std::max(y1, y);
}

Extent Extent::padded_square(double frac) const {
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  double half = 0.5 * std::max(x1 - x0, y1 - y0) * (1 + 2 * frac);
  if (!(half > 0)) half = 1.0;
  return {cx - half, cx + half, cy - half, cy + half, true};
}

}  // namespace orbita::render::detail
