#include "orbita/maps/gas_map.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orbita/core/errors.hpp"
#include "orbita/maps/column.hpp"
#include "orbita/maps/grid_map.hpp"
#include "orbita/maps/grid_shape.hpp"
#include "orbita/maps/group_view.hpp"
#include "orbita/maps/slice.hpp"

namespace orbita::maps {
namespace {

// Periodic images reach beyond the box by their support: outside a periodic box there is no
// gas, so pixels (and cells) there are cleared (a non-square box, e.g. the Sod tube, is then
// drawn with sharp walls).
void clear_outside_box(const PeriodicBox& b, GasMap& out) {
  auto outside = [&](int d, double x) { return b.periodic[d] && (x < b.lo[d] || x > b.hi[d]); };
  Map2D& m = out.map;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      if (outside(0, m.x0 + (i + 0.5) * m.dx()) || outside(1, m.y0 + (j + 0.5) * m.dy()))
        m.at(i, j) = 0.0;
  if (!out.grid) return;
  Grid3D& g = *out.grid;
  for (int l = 0; l < g.n[2]; ++l)
    for (int k = 0; k < g.n[1]; ++k)
      for (int i = 0; i < g.n[0]; ++i)
        if (outside(0, g.lo[0] + (i + 0.5) * g.spacing(0)) ||
            outside(1, g.lo[1] + (k + 0.5) * g.spacing(1)) ||
            outside(2, g.lo[2] + (l + 0.5) * g.spacing(2)))
          g.v[g.index(i, k, l)] = 0.0;
}

}  // namespace

std::string field_title(const io::Snapshot& s, const MapOptions& o) {
  const std::string base = o.field.substr(
      0, o.field.rfind('.') == std::string::npos ? o.field.size() : o.field.rfind('.'));
  const io::Dataset* d = s.gas.find(base);
  if (!d) d = s.gas.find(o.field);
  const std::string unit = d ? s.units.label(d->info.dim) : "?";
  return o.field + " [" + unit + "]";
}

std::vector<double> particle_values(const io::Snapshot& s, const MapOptions& o,
                                    std::vector<std::array<double, 3>>& uvw) {
  const ParticleGroupView gas = group_view(s.gas, "gas");
  SphSample p = gather(gas, o.field, o.axis);
  uvw.resize(p.u.size());
  for (std::size_t i = 0; i < p.u.size(); ++i) uvw[i] = {p.u[i], p.v[i], p.w[i]};
  if (!p.density) return std::move(p.a);
  const FieldView* rho = gas.find("Density");
  if (!rho) throw InputError("render: gas has no Density field");
  std::vector<double> v(gas.count);
  for (std::size_t i = 0; i < gas.count; ++i) v[i] = rho->at(i);
  return v;
}

SphSample gas_sample(const io::Snapshot& s, const MapOptions& o, const RunScan& scan,
                     double support_radius) {
  SphSample p = gather(group_view(s.gas, "gas"), o.field, o.axis);
  if (scan.box) add_periodic_images(p, *scan.box, support_radius, o.mode != Mode::column);
  return p;
}

GasMap gas_map(const io::Snapshot& s, const MapOptions& o, const RunScan& scan,
               const ProjectedKernel& kernel) {
  const SphSample p = gas_sample(s, o, scan, kernel.radius());
  PlaneSpec plane;
  plane.nx = plane.ny = o.resolution;
  plane.x0 = scan.extent.x0, plane.x1 = scan.extent.x1;
  plane.y0 = scan.extent.y0, plane.y1 = scan.extent.y1;
  plane.w0 = scan.w0;
  GasMap out;
  switch (o.mode) {
    case Mode::column:
      out.map = column_map(p, plane, kernel, ColumnMethod::pyramid, o.weight);
      if (o.weight == ProjectionWeight::density)
        out.title = p.density ? "Mass-weighted mean density [" + s.units.label({-3, 1, 0}) + "]"
                              : field_title(s, o) + ", density-weighted";
      else
        out.title = p.density ? "Column density [" + s.units.label({-2, 1, 0}) + "]"
                              : field_title(s, o) + ", mass-weighted";
      break;
    case Mode::view3d:
      throw InputError("render: 3d views are particle pictures, not maps (use particles3d)");
    case Mode::profile:
      throw InputError("render: profiles are plots against x, not maps (use profile_panels)");
    case Mode::slice:
      out.map = slice_map(p, plane, scan.kernel, o.shepard);
      {
        char where[64];
        std::snprintf(where, sizeof where, ", slice %c = %.3g", char('x' + plane_axes(o.axis).w),
                      std::abs(scan.w0) < 1e-12 * (plane.x1 - plane.x0) ? 0.0 : scan.w0);
        out.title = field_title(s, o) + where;
      }
      break;
    case Mode::grid:
    case Mode::volume: {
      Grid3D g = grid_shape(o, scan);
      const int n = g.n[0], nz = g.n[2];
      check_grid_memory(std::size_t(n) * n * nz, o.shepard, omp_get_max_threads());
      grid_map(p, g, scan.kernel, o.shepard);
      // The picture: the grid layer through the slice depth w0 (the middle one).
      out.map = Map2D{n, n, plane.x0, plane.x1, plane.y0, plane.y1, {}};
      out.map.v.assign(g.v.begin() + std::ptrdiff_t(g.index(0, 0, nz / 2)),
                       g.v.begin() + std::ptrdiff_t(g.index(0, 0, nz / 2) + std::size_t(n) * n));
      out.title =
          field_title(s, o) + " (grid " + std::to_string(n) + "^2 x " + std::to_string(nz) + ")";
      out.grid = std::move(g);
      break;
    }
  }
  if (scan.box) clear_outside_box(*scan.box, out);
  return out;
}

}  // namespace orbita::maps
