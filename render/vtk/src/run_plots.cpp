#include "run_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "orbita/render/image.hpp"

namespace orbita::render::detail {

namespace {

// energy_components.png: kinetic, thermal, potential (those non-zero in some row) and total
// energy against time, on a linear axis.
void write_energy_components(FrameRenderer& frames, const std::vector<Conserved>& rows,
                             const UnitSystem& units, const std::string& t_label,
                             const std::filesystem::path& dir,
                             std::vector<std::filesystem::path>& written) {
  // Each component keeps its colour whichever are drawn; the total (black) goes first, under
  // the component it equals when there is only one.
  struct Component {
    const char* name;
    int colour;
    double (*of)(const Conserved&);
  };
  const Component components[] = {{"total", 7, [](const Conserved& c) { return c.total(); }},
                                  {"kinetic", 0, [](const Conserved& c) { return c.kinetic; }},
                                  {"thermal", 1, [](const Conserved& c) { return c.thermal; }},
                                  {"potential", 2, [](const Conserved& c) { return c.potential; }}};
  PlotSpec spec{"Energy", t_label, "energy [" + units.label(dim::energy) + "]", false, {}};
  spec.show_legend = true;
  for (const Component& c : components) {
    Series s{c.name, {}, {}, c.colour};
    bool nonzero = false;
    for (const Conserved& r : rows) {
      s.x.push_back(units.display_time(r.time));
      s.y.push_back(c.of(r));
      nonzero = nonzero || s.y.back() != 0;
    }
    if (nonzero || std::string(c.name) == "total") spec.series.push_back(std::move(s));
  }
  // The y range by hand: VTK's automatic one loses lines that vary by little against their size
  // (a circular orbit's constant energies), and the legend (top right) gets headroom above.
  double lo = 1e300, hi = -1e300;
  for (const Series& s : spec.series)
    for (double y : s.y) lo = std::min(lo, y), hi = std::max(hi, y);
  const double span = std::max(hi - lo, 1e-3 * std::max(std::abs(lo), std::abs(hi)));
  if (span > 0) spec.y_range = {lo - 0.05 * span, hi + 0.35 * span};
  const auto p = dir / "energy_components.png";
  write_png(p, frames.plot(spec));
  written.push_back(p);
}

}  // namespace

void write_run_plots(FrameRenderer& frames, const io::Timeseries& ts, const UnitSystem& units,
                     const std::filesystem::path& dir,
                     std::vector<std::filesystem::path>& written) {
  const std::string t_label = "time [" + units.display_time_label + "]";
  const std::vector<Conserved>& rows = ts.rows;
  if (rows.size() >= 2) {
    const double e0 = rows[0].total();
    Series s{"|dE/E0|", {}, {}};
    for (std::size_t i = 1; i < rows.size(); ++i) {
      s.x.push_back(units.display_time(rows[i].time));
      s.y.push_back(e0 != 0 ? std::abs((rows[i].total() - e0) / e0)
                            : std::abs(rows[i].total() - e0));
    }
    PlotSpec spec{
        "Relative energy error", t_label, e0 != 0 ? "|E - E0| / |E0|" : "|E - E0|", true, {s}};
    const auto p = dir / "energy_error.png";
    write_png(p, frames.plot(spec));
    written.push_back(p);
  }
  if (rows.size() >= 2) write_energy_components(frames, rows, units, t_label, dir, written);
  if (rows.size() >= 2) {
    // |L - L0| / |L0| of the total angular momentum vector (|L - L0| when L0 = 0).
    const Vec3 L0 = rows[0].angular_momentum;
    const double n0 = L0.norm();
    Series s{"|dL|/|L0|", {}, {}};
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double d = (rows[i].angular_momentum - L0).norm();
      s.x.push_back(units.display_time(rows[i].time));
      s.y.push_back(n0 > 0 ? d / n0 : d);
    }
    // Exactly conserved (every row equal to the first): nothing to show on a log axis.
    if (std::any_of(s.y.begin(), s.y.end(), [](double y) { return y > 0; })) {
      PlotSpec spec{
          "Angular momentum error", t_label, n0 > 0 ? "|L - L0| / |L0|" : "|L - L0|", true, {s}};
      const auto p = dir / "angular_momentum_error.png";
      write_png(p, frames.plot(spec));
      written.push_back(p);
    }
  }
  if (ts.orbit_time.size() >= 2 && !ts.eccentricity.empty()) {
    PlotSpec spec{"Osculating eccentricity", t_label, "e", false, {}};
    const std::size_t bodies = ts.body_names.size();
    // Body 0 is the reference of the heliocentric elements (no orbit of its own) when there are
    // several bodies.
    for (std::size_t b = bodies > 1 ? 1 : 0; b < bodies; ++b) {
      Series s{ts.body_names[b], {}, {}};
      for (std::size_t r = 0; r < ts.orbit_time.size() && r < ts.eccentricity.size(); ++r) {
        if (b >= ts.eccentricity[r].size() || !std::isfinite(ts.eccentricity[r][b])) continue;
        s.x.push_back(units.display_time(ts.orbit_time[r]));
        s.y.push_back(ts.eccentricity[r][b]);
      }
      spec.series.push_back(std::move(s));
    }
    // A conserved eccentricity (two bodies: constant to ~1e-10) would be a flat line on an axis
    // whose ticks all read the same rounded value: plot e - e(0) per body instead, with e(0) in
    // the legend, when every series varies by less than 1e-3 of its scale.
    bool flat = !spec.series.empty();
    for (const Series& s : spec.series) {
      if (s.y.empty()) continue;
      const auto [lo, hi] = std::minmax_element(s.y.begin(), s.y.end());
      flat = flat && *hi - *lo < 1e-3 * std::max(std::abs(*hi), 1e-3);
    }
    if (flat) {
      spec.y_label = "e - e(0)";
      spec.title = "Osculating eccentricity: change since t = 0";
      spec.series.erase(std::remove_if(spec.series.begin(), spec.series.end(),
                                       [](const Series& s) { return s.y.empty(); }),
                        spec.series.end());
      for (Series& s : spec.series) {
        const double e0 = s.y.front();
        for (double& y : s.y) y -= e0;
        char name[96];
        std::snprintf(name, sizeof name, "%s (e(0) = %.6g)", s.name.c_str(), e0);
        s.name = name;
      }
      spec.show_legend = true;
    }
    const auto p = dir / "eccentricity.png";
    write_png(p, frames.plot(spec));
    written.push_back(p);
  }
}

}  // namespace orbita::render::detail
