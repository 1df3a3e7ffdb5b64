#include "orbita/maps/surface_density.hpp"

#include "orbita/core/errors.hpp"
#include "orbita/maps/column.hpp"

namespace orbita::maps {

SphSample collisionless_sample(const ParticleGroupView& g, const std::vector<double>& h,
                               Axis axis) {
  const FieldView* c = g.find("Coordinates");
  const FieldView* m = g.find("Masses");
  if (!c || c->components != 3 || !m)
    throw InputError("render: " + g.kind + " particles need Coordinates and Masses");
  if (h.size() != g.count)
    throw InputError("render: " + g.kind + ": one smoothing length per particle needed");
  const PlaneAxes ax = plane_axes(axis);
  SphSample p;
  p.u.resize(g.count), p.v.resize(g.count), p.w.resize(g.count), p.m.resize(g.count);
  for (std::size_t i = 0; i < g.count; ++i) {
    p.u[i] = c->at(i, ax.u), p.v[i] = c->at(i, ax.v), p.w[i] = c->at(i, ax.w);
    p.m[i] = m->at(i);
  }
  p.h = h;
  p.field = "Density";
  return p;
}

Map2D surface_density(const SphSample& p, const PlaneSpec& plane, const ProjectedKernel& k) {
  return column_sum(p, p.m, plane, k, ColumnMethod::pyramid);
}

}  // namespace orbita::maps
