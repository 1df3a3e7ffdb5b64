#include "orbita/maps/rotation_curve.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/maps/galaxy_maps.hpp"

namespace orbita::maps {
namespace {

// Sorted distances from c and the cumulative mass at each (empty when g lacks the fields).
struct Enclosed {
  std::vector<double> r, m;
  double at(double radius) const {
    const auto k = std::upper_bound(r.begin(), r.end(), radius) - r.begin();
    return k == 0 ? 0.0 : m[std::size_t(k - 1)];
  }
};

Enclosed enclosed(const io::ParticleGroup& g, const std::array<double, 3>& c) {
  Enclosed e;
  const io::Dataset* x = g.find("Coordinates");
  const io::Dataset* m = g.find("Masses");
  if (g.count == 0 || !x || !m || x->values.size() != 3 * g.count || m->values.size() != g.count)
    return e;
  std::vector<std::pair<double, double>> rm(g.count);
  for (std::size_t i = 0; i < g.count; ++i) {
    const double dx = x->values[3 * i] - c[0], dy = x->values[3 * i + 1] - c[1],
                 dz = x->values[3 * i + 2] - c[2];
    rm[i] = {std::sqrt(dx * dx + dy * dy + dz * dz), m->values[i]};
  }
  std::sort(rm.begin(), rm.end());
  double acc = 0;
  for (const auto& [r, mi] : rm) e.r.push_back(r), e.m.push_back(acc += mi);
  return e;
}

}  // namespace

RotationCurve rotation_curve(const io::Snapshot& s, const RotationCurveOptions& o,
                             const AnalyticRotationProvider& analytic) {
  RotationCurve rc;
  rc.centre = galaxy_centre(s);
  const std::pair<const io::ParticleGroup*, const char*> groups[] = {
      {&s.stars, "stars"},
      {&s.gas, "gas"},
      {&s.dark_matter, "dark matter"},
      {&s.points, "point masses"}};
  std::vector<std::pair<std::string, Enclosed>> parts;
  for (const auto& [g, name] : groups)
    if (Enclosed e = enclosed(*g, rc.centre.position); !e.r.empty())
      parts.emplace_back(name, std::move(e));
  if (parts.empty()) throw InputError("render: a rotation curve needs particles with masses");
  const double r_max = o.r_max > 0 ? o.r_max : galaxy_view(s).half_width;
  const int n = std::max(2, o.points);
  for (int k = 1; k <= n; ++k) rc.R.push_back(r_max * k / n);
  RotationCurve::Curve total{"total", std::vector<double>(rc.R.size(), 0.0)};
  for (const auto& [name, e] : parts) {
    RotationCurve::Curve c{name, {}};
    for (std::size_t k = 0; k < rc.R.size(); ++k) {
      const double m = e.at(rc.R[k]);
      c.v.push_back(std::sqrt(m / rc.R[k]));
      total.v[k] += m;
    }
    rc.measured.push_back(std::move(c));
  }
  for (std::size_t k = 0; k < rc.R.size(); ++k) total.v[k] = std::sqrt(total.v[k] / rc.R[k]);
  if (parts.size() > 1) rc.measured.push_back(std::move(total));
  if (analytic)
    for (AnalyticCurve& a : analytic(s.scene_toml, rc.R))
      if (a.v.size() == rc.R.size()) rc.analytic.push_back(std::move(a));
  return rc;
}

}  // namespace orbita::maps
