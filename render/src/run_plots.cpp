#include "run_plots.hpp"

#include <cmath>

namespace orbita::render::detail {

void write_run_plots(FrameRenderer& frames, const io::Timeseries& ts, const UnitSystem& units,
                     const std::filesystem::path& dir, std::vector<std::filesystem::path>& written) {
  const std::string t_label = "time [" + units.display_time_label + "]";
  if (ts.time.size() >= 2 && ts.energy_total.size() == ts.time.size()) {
    const double e0 = ts.energy_total[0];
    Series s{"|dE/E0|", {}, {}};
    for (std::size_t i = 1; i < ts.time.size(); ++i) {
      s.x.push_back(units.display_time(ts.time[i]));
      s.y.push_back(e0 != 0 ? std::abs((ts.energy_total[i] - e0) / e0)
                            : std::abs(ts.energy_total[i] - e0));
    }
    PlotSpec spec{"Relative energy error", t_label, e0 != 0 ? "|E - E0| / |E0|" : "|E - E0|", true,
                  {s}};
    const auto p = dir / "energy_error.png";
    write_png(p, frames.plot(spec));
    written.push_back(p);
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
    const auto p = dir / "eccentricity.png";
    write_png(p, frames.plot(spec));
    written.push_back(p);
  }
}

}  // namespace orbita::render::detail
