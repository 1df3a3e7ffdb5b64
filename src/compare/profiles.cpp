#include "orbita/compare/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orbita/compare/analytic.hpp"
#include "orbita/io/snapshot.hpp"

namespace orbita::compare {

namespace {

struct Quantity {
  std::string title, y_label;
  int which;  // 0 density, 1 velocity (x or radial), 2 pressure
};

// Per-particle value of a quantity (velocity: x component, or radial for Sedov).
double value(const io::Snapshot& s, Solution k, int which, std::size_t i) {
  if (which == 0) return s.gas.find("Density")->values[i];
  if (which == 2) return s.gas.find("Pressure")->values[i];
  const double* v = s.gas.find("Velocities")->values.data() + 3 * i;
  if (k != Solution::sedov) return v[0];
  const double* x = s.gas.find("Coordinates")->values.data() + 3 * i;
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  return r > 0 ? (x[0] * v[0] + x[1] * v[1] + x[2] * v[2]) / r : 0.0;
}

Curve binned(const io::Snapshot& s, Solution k, int which, double lo, double hi, int bins,
             const std::string& name) {
  std::vector<double> sum(bins, 0.0);
  std::vector<int> n(bins, 0);
  for (std::size_t i = 0; i < s.gas.count; ++i) {
    const double q = GasSolution::coordinate(k, s, i);
    const int b = static_cast<int>(std::floor((q - lo) / (hi - lo) * bins));
    if (b < 0 || b >= bins) continue;
    sum[b] += value(s, k, which, i);
    ++n[b];
  }
  Curve c;
  c.name = name;
  for (int b = 0; b < bins; ++b)
    if (n[b] > 0) {
      c.x.push_back(lo + (b + 0.5) * (hi - lo) / bins);
      c.y.push_back(sum[b] / n[b]);
    }
  return c;
}

}  // namespace

std::vector<ProfileChart> profile_charts(const std::vector<ProfileRun>& runs) {
  if (runs.empty()) return {};
  std::vector<io::Snapshot> snaps;
  for (const auto& r : runs) snaps.push_back(io::read_snapshot(r.snapshot));
  const Solution k = solution_of(snaps.front());
  if (k == Solution::none || k == Solution::kepler) return {};
  const GasSolution exact(snaps.front());
  std::vector<Quantity> qs = {{"Density", "rho", 0}};
  if (k == Solution::sod)
    qs = {{"Density", "rho", 0}, {"Velocity", "v_x", 1}, {"Pressure", "P", 2}};
  const int bins = k == Solution::sod ? 100 : k == Solution::sedov ? 60 : 40;
  // One range for every run: the particles' coordinate range over all of them.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : snaps)
    for (std::size_t i = 0; i < s.gas.count; ++i) {
      const double q = GasSolution::coordinate(k, s, i);
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
  if (k == Solution::sedov) lo = 0;
  if (!(hi > lo)) return {};
  const std::string x_label(k == Solution::sedov ? "r" : "x");
  std::vector<ProfileChart> out;
  for (const Quantity& q : qs) {
    ProfileChart c;
    c.quantity = q.title;
    c.x_label = x_label;
    c.y_label = q.y_label;
    c.time = snaps.front().time;
    for (std::size_t r = 0; r < runs.size(); ++r)
      c.curves.push_back(binned(snaps[r], k, q.which, lo, hi, bins, runs[r].name));
    Curve ex;
    ex.name = "exact";
    const int n = 600;
    for (int i = 0; i <= n; ++i) {
      const double x = lo + (hi - lo) * i / n;
      if (k == Solution::sedov && x == 0) continue;
      const ExactState e = exact.at(x, c.time);
      ex.x.push_back(x);
      ex.y.push_back(q.which == 0 ? e.rho : q.which == 1 ? e.v : e.P);
    }
    c.curves.push_back(std::move(ex));
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace orbita::compare
