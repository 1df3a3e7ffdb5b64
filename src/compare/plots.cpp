#include "orbita/compare/plots.hpp"

#ifdef ORBITA_HAVE_RENDER
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/gas_map.hpp"
#include "orbita/maps/options.hpp"
#include "orbita/maps/projected_kernel.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/render/frames.hpp"
#include "orbita/render/image.hpp"
#endif

namespace orbita::compare {

#ifndef ORBITA_HAVE_RENDER

bool pictures_available() {
  return false;
}

std::vector<Figure> draw_figures(const std::vector<PlotRun>&, const std::vector<PlotRun>&,
                                 const std::vector<ProfileChart>&, const std::filesystem::path&,
                                 std::vector<std::string>& notes) {
  notes.push_back(
      "No pictures: this orbita was built without the render module (ORBITA_WITH_RENDER=OFF); "
      "the energy chart, the profiles and the maps need it.");
  return {};
}

#else

namespace {

constexpr int kChartWidth = 1000, kChartHeight = 560, kMapSide = 420;

// At most `n` points: the largest value of each run of consecutive rows (keeps the envelope of a
// log chart).
render::Series decimated(const std::string& name, const std::vector<double>& x,
                         const std::vector<double>& y, std::size_t n) {
  render::Series s;
  s.name = name;
  const std::size_t chunk = std::max<std::size_t>(1, (x.size() + n - 1) / n);
  for (std::size_t i = 0; i < x.size(); i += chunk) {
    std::size_t best = i;
    for (std::size_t j = i; j < std::min(x.size(), i + chunk); ++j)
      if (y[j] > y[best]) best = j;
    s.x.push_back(x[best]);
    s.y.push_back(y[best]);
  }
  return s;
}

struct RunPicture {
  std::string name;
  io::Snapshot snap;
  io::Timeseries ts;
  maps::RunScan scan;
};

void draw_maps(const std::vector<PlotRun>& runs, const std::filesystem::path& dir,
               std::vector<Figure>& figs, std::vector<std::string>& notes) {
  std::vector<RunPicture> pics;
  for (const PlotRun& r : runs) {
    RunPicture p;
    p.name = r.name;
    p.snap = io::read_snapshot(r.measures->last_snapshot);
    p.ts = io::read_timeseries(r.dir / "timeseries.h5");
    p.scan = maps::scan_run({r.measures->last_snapshot}, p.ts, maps::Axis::z);
    pics.push_back(std::move(p));
  }
  if (pics.empty()) return;
  const bool gas = pics.front().scan.has_gas;
  if (gas && pics.front().snap.domain.dim < 2) {
    notes.push_back("No maps: a 1D run has no picture beyond its profiles.");
    return;
  }
  // One view for all: the first run's.
  const maps::Extent view = pics.front().scan.extent;
  std::vector<maps::Map2D> gas_maps;
  std::string title;
  maps::MapOptions o;
  o.mode = maps::Mode::column;
  o.resolution = kMapSide;
  if (gas) {
    for (RunPicture& p : pics) {
      p.scan.extent = view;
      const maps::ProjectedKernel kernel(p.scan.kernel);
      maps::GasMap g = maps::gas_map(p.snap, o, p.scan, kernel);
      title = g.title;
      gas_maps.push_back(std::move(g.map));
    }
  }
  // One colour scale: the automatic log range over every map's pixels.
  std::vector<double> all;
  for (const auto& m : gas_maps) all.insert(all.end(), m.v.begin(), m.v.end());
  const maps::ColourScale scale = maps::auto_scale(all, true);
  render::FrameRenderer frames(gas ? kMapSide + 2 * std::max(48, kMapSide / 8) : kMapSide,
                               kMapSide);
  for (std::size_t i = 0; i < pics.size(); ++i) {
    const RunPicture& p = pics[i];
    render::FrameInfo info;
    info.time = p.snap.time;
    info.units = p.snap.units;
    info.axis = maps::Axis::z;
    info.x0 = view.x0, info.x1 = view.x1, info.y0 = view.y0, info.y1 = view.y1;
    const ParticleGroupView points = p.snap.points.view("point_masses");
    maps::RgbImage img = gas ? frames.map(gas_maps[i], scale, maps::ColourMap::viridis, title,
                                          p.snap.points.count ? &points : nullptr, p.ts, info)
                             : frames.orbits(points, p.ts, info);
    const std::string file = "map_" + std::to_string(i) + ".png";
    render::write_png(dir / file, img);
    figs.push_back({p.name, file,
                    gas ? fmt::format("Column density at t = {:.4g}, log colour scale {:.3g} .. "
                                      "{:.3g} shared by every map.",
                                      p.snap.time, scale.lo, scale.hi)
                        : fmt::format("Orbits and trails up to t = {:.4g}, the same view for every "
                                      "variant.",
                                      p.snap.time),
                    true});
  }
}

}  // namespace

bool pictures_available() {
  return true;
}

std::vector<Figure> draw_figures(const std::vector<PlotRun>& runs,
                                 const std::vector<PlotRun>& map_runs,
                                 const std::vector<ProfileChart>& profiles,
                                 const std::filesystem::path& dir,
                                 std::vector<std::string>& notes) {
  std::vector<Figure> figs;
  if (runs.empty()) return figs;
  try {
    render::FrameRenderer charts(kChartWidth, kChartHeight);
    render::PlotSpec e;
    e.title = "Energy error |E(t) - E(0)| / |E(0)|";
    e.x_label = "t";
    e.y_label = "|dE/E0|";
    e.log_y = true;
    e.show_legend = true;
    for (const PlotRun& r : runs)
      e.series.push_back(decimated(r.name, r.measures->time, r.measures->energy_error, 3000));
    render::write_png(dir / "energy_error.png", charts.plot(e));
    figs.push_back({"Energy error against time", "energy_error.png",
                    "Every variant in one chart, log scale (rows with zero error are not drawn).",
                    false});
    for (std::size_t k = 0; k < profiles.size(); ++k) {
      const ProfileChart& c = profiles[k];
      render::PlotSpec p;
      p.title = fmt::format("{} at t = {:.4g}", c.quantity, c.time);
      p.x_label = c.x_label;
      p.y_label = c.y_label;
      p.show_legend = true;
      // Colours follow the series index: every run keeps its colour of the energy chart (runs
      // not in the profiles get an empty series, which is not drawn) and the exact solution is
      // black, the palette's eighth colour.
      for (const PlotRun& r : runs) {
        render::Series se;
        se.name = r.name;
        for (const Curve& cv : c.curves)
          if (cv.name == r.name) se.x = cv.x, se.y = cv.y;
        p.series.push_back(std::move(se));
      }
      while (p.series.size() % 8 != 7) p.series.push_back({});
      p.series.push_back({c.curves.back().name, c.curves.back().x, c.curves.back().y});
      const std::string file = "profile_" + std::to_string(k) + ".png";
      render::write_png(dir / file, charts.plot(p));
      figs.push_back({c.quantity + " profile", file,
                      fmt::format("Binned mean of {} over the particles of each variant's last "
                                  "snapshot, and the exact solution (\"exact\") at t = {:.4g}.",
                                  c.y_label, c.time),
                      false});
    }
  } catch (const std::exception& ex) {
    notes.push_back(std::string("Charts not drawn: ") + ex.what());
  }
  try {
    draw_maps(map_runs, dir, figs, notes);
  } catch (const std::exception& ex) {
    notes.push_back(std::string("Maps not drawn: ") + ex.what());
  }
  return figs;
}

#endif

}  // namespace orbita::compare
