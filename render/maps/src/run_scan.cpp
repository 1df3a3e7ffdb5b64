#include "orbita/maps/run_scan.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/maps/group_view.hpp"
#include "orbita/maps/snapshot_check.hpp"
#include "snapshot_box.hpp"

namespace orbita::maps {
namespace {

// q-quantile of v (v is reordered).
double quantile(std::vector<double>& v, double q) {
  const auto k = std::size_t(q * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

// The snapshot at `path`, or nullopt after telling `damaged` why it cannot be read or drawn.
std::optional<io::Snapshot> read_checked(const std::filesystem::path& path,
                                         const DamageReport& damaged) {
  std::string why;
  try {
    io::Snapshot s = io::read_snapshot(path);
    why = snapshot_damage(s);
    if (why.empty()) return s;
  } catch (const std::exception& e) {
    if (!damaged) throw;
    why = exception_reason(e);
  }
  if (!damaged) throw FileError(path.string() + ": " + why);
  damaged(path, why);
  return std::nullopt;
}

}  // namespace

kernels::KernelKind snapshot_kernel(const io::Snapshot& s) {
  std::string name = s.parameter("sph.kernel", "\"cubic\"");
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
    name = name.substr(1, name.size() - 2);
  return kernels::parse_kernel(name);
}

RunScan scan_run(const std::vector<std::filesystem::path>& snapshots, const io::Timeseries& ts,
                 Axis axis, const DamageReport& damaged) {
  RunScan r;
  const PlaneAxes ax = plane_axes(axis);
  Extent points, gas;
  double wlo = 0, whi = 0;
  bool first_gas = true;
  for (const auto& path : snapshots) {
    const std::optional<io::Snapshot> read = read_checked(path, damaged);
    if (!read) continue;
    const io::Snapshot& s = *read;
    const std::string stem = path.stem().string();  // snapshot_NNNN
    r.snapshots.push_back(path);
    r.labels.push_back(stem.substr(stem.find('_') + 1));
    if (r.times.empty()) r.units = s.units;
    r.times.push_back(s.time);
    if (const io::Dataset* c = s.points.find("Coordinates"); c && c->components == 3)
      for (std::size_t i = 0; i < s.points.count; ++i)
        points.include(c->values[3 * i + ax.u], c->values[3 * i + ax.v]);
    const io::Dataset* c = s.gas.find("Coordinates");
    if (s.gas.count == 0 || !c || c->components != 3) continue;
    // Gas: 0.5 % - 99.5 % quantiles, so a few escaping particles do not shrink the picture.
    std::vector<double> u(s.gas.count), v(s.gas.count), w(s.gas.count);
    for (std::size_t i = 0; i < s.gas.count; ++i)
      u[i] = c->values[3 * i + ax.u], v[i] = c->values[3 * i + ax.v],
      w[i] = c->values[3 * i + ax.w];
    if (first_gas) {
      r.has_gas = true;
      r.kernel = snapshot_kernel(s);
      r.box = detail::snapshot_box(s, axis);
      r.gas_fields = field_entries(group_view(s.gas, "gas"));
      const io::Dataset* m = s.gas.find("Masses");
      double mw = 0, ms = 0;
      for (std::size_t i = 0; i < s.gas.count; ++i) {
        const double mi = m ? m->values[i] : 1.0;
        mw += mi * w[i], ms += mi;
      }
      r.w0 = ms > 0 ? mw / ms : 0.0;
      wlo = *std::min_element(w.begin(), w.end());
      whi = *std::max_element(w.begin(), w.end());
      first_gas = false;
    }
    const double lo = 0.005, hi = 0.995;
    gas.include(quantile(u, lo), quantile(v, lo));
    gas.include(quantile(u, hi), quantile(v, hi));
    // Depth of 3D grids: the same quantiles along the line of sight, over every snapshot.
    wlo = std::min(wlo, quantile(w, lo)), whi = std::max(whi, quantile(w, hi));
  }
  for (const auto& row : ts.position)
    for (const auto& x : row) points.include(x[ax.u], x[ax.v]);
  Extent all = gas;
  if (points.set) {
    all.include(points.x0, points.y0);
    all.include(points.x1, points.y1);
  }
  r.extent = all.set ? all.padded_square(r.has_gas ? 0.1 : 0.08) : Extent{-1, 1, -1, 1, true};
  if (r.box && r.box->periodic[0] && r.box->periodic[1]) {
    const double lu = r.box->hi[0] - r.box->lo[0], lv = r.box->hi[1] - r.box->lo[1];
    if (std::abs(lu - lv) <= 1e-9 * lu)
      r.extent = {r.box->lo[0], r.box->hi[0], r.box->lo[1], r.box->hi[1], true};
  }
  // Depth range of the 3D grid: the gas extent along w, padded like the plane.
  const double wc = 0.5 * (wlo + whi), wh = 0.5 * (whi - wlo) * 1.2 + 1e-12;
  r.depth = {wc - wh, wc + wh};
  if (r.box && r.box->periodic[2]) r.depth = {r.box->lo[2], r.box->hi[2]};
  return r;
}

}  // namespace orbita::maps
