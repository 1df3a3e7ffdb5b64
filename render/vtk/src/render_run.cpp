// `orbita render RUN_DIR`: the orchestration (see render_run.hpp for the files written).
#include "orbita/render/render_run.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>

#include "movie.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/core/progress.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/gas_map.hpp"
#include "orbita/maps/group_view.hpp"
#include "orbita/maps/projected_kernel.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/maps/shock_tube.hpp"
#include "orbita/render/frames.hpp"
#include "orbita/render/image.hpp"
#include "orbita/render/vtk_export.hpp"
#include "profile_plotter.hpp"
#include "run_plots.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;

// Maps kept between the two passes of a gas run up to this size; beyond it they are recomputed.
constexpr std::size_t kMapCacheBytes = std::size_t(512) << 20;
// Size of the time-series charts, and of each of the four panels of a profile picture.
constexpr int kPlotWidth = 800, kPlotHeight = 500;
constexpr int kPanelWidth = 640, kPanelHeight = 400;

struct Outputs {
  fs::path dir, vtk_dir;
  RenderSummary summary;
  std::vector<PvdEntry> pvd;
};

void make_dir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) throw FileError("cannot create " + p.string() + ": " + ec.message());
}

FrameInfo frame_info(const io::Snapshot& s, const maps::RunScan& scan, maps::Axis axis) {
  FrameInfo f;
  f.time = s.time;
  f.units = s.units;
  f.axis = axis;
  f.x0 = scan.extent.x0, f.x1 = scan.extent.x1, f.y0 = scan.extent.y0, f.y1 = scan.extent.y1;
  return f;
}

void write_particles(const io::Snapshot& s, const std::string& label, Outputs& out) {
  const std::pair<const io::ParticleGroup*, const char*> groups[] = {{&s.gas, "gas"},
                                                                     {&s.points, "points"}};
  for (int part = 0; part < 2; ++part) {
    const auto& [g, name] = groups[part];
    if (g->count == 0) continue;
    const std::string file = std::string(name) + "_" + label + ".vtu";
    write_vtu(out.vtk_dir / file, maps::group_view(*g, part == 0 ? "gas" : "point_masses"));
    out.summary.vtk_files.push_back(out.vtk_dir / file);
    out.pvd.push_back({s.time, part, "vtk/" + file});
  }
}

// Widens `range` (lo, hi) to cover the values of a map or grid.
void widen(maps::ColourScale& range, bool& any, const std::vector<double>& v, bool log) {
  const maps::ColourScale s = maps::auto_scale(v, log);
  if (!any) range = s;
  range.lo = std::min(range.lo, s.lo);
  range.hi = std::max(range.hi, s.hi);
  range.log = log;
  any = true;
}

std::string frame_prefix(const RenderOptions& o, bool gas) {
  if (!gas) return "orbits_";
  std::string f = o.field;
  for (char& c : f)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return f + "_" + maps::to_string(o.mode) + "_";
}

}  // namespace

RenderSummary render_run(const fs::path& run_dir, const RenderOptions& o) {
  validate(o);
  if (!fs::is_directory(run_dir)) throw InputError("render: no run directory " + run_dir.string());
  const auto snapshots = io::list_snapshots(run_dir);
  if (snapshots.empty()) throw InputError("render: no snapshot_NNNN.h5 in " + run_dir.string());
  io::Timeseries ts;
  const fs::path ts_path = run_dir / "timeseries.h5";
  if (fs::exists(ts_path)) ts = io::read_timeseries(ts_path);

  Outputs out;
  out.dir = run_dir / "render";
  out.vtk_dir = out.dir / "vtk";
  make_dir(out.dir);
  if (o.vtk || o.mode == maps::Mode::grid || o.mode == maps::Mode::volume) make_dir(out.vtk_dir);
  out.summary.snapshots = snapshots.size();

  const maps::RunScan scan0 = maps::scan_run(snapshots, ts, o.axis);
  // --mode profile draws only the profiles: the gas maps are skipped as if there were no gas
  // (N-body frames of the point masses are still drawn).
  const bool profile_only = o.mode == maps::Mode::profile;
  maps::RunScan scan = scan0;
  if (profile_only) scan.has_gas = false;
  std::optional<detail::ProfilePlotter> profiles;
  const std::string prefix = frame_prefix(o, scan.has_gas);
  // Gas frames get a side panel for the colour bar.
  const int panel = scan.has_gas ? 2 * std::max(48, o.resolution / 8) : 0;
  FrameRenderer frames(o.resolution + panel, o.resolution);
  const std::size_t n = snapshots.size();
  const std::size_t passes = scan.has_gas ? 2 : 1;
  std::optional<Progress> progress;
  if (!o.quiet) progress.emplace(Progress::counting("render", "frame", passes * n, stderr, 2.0));
  auto tick = [&](std::size_t k, const std::string& what) {
    if (progress) progress->update(k + 1, double(k + 1), what);
  };
  auto save = [&](const maps::RgbImage& img, const std::string& name) {
    const fs::path p = out.dir / name;
    write_png(p, img);
    out.summary.pictures.push_back(p);
  };

  // Pass 1: VTK files, N-body frames, gas maps and their common colour range.
  std::optional<maps::ProjectedKernel> kernel;
  if (scan.has_gas) kernel.emplace(scan.kernel);
  std::vector<maps::Map2D> cache;
  std::vector<io::ParticleGroup> points;  // small: kept for the overlays of pass 2
  std::string title;
  maps::ColourScale range{};
  bool any = false;
  const bool keep = n * std::size_t(o.resolution) * o.resolution * sizeof(double) <= kMapCacheBytes;
  for (std::size_t k = 0; k < n; ++k) {
    const io::Snapshot s = io::read_snapshot(snapshots[k]);
    const std::string& label = scan.labels[k];
    if (o.vtk) write_particles(s, label, out);
    // Profiles: always for shock tubes (their maps say little), on request for any gas run.
    if (s.gas.count > 0 && (profile_only || maps::is_shock_tube(s))) {
      if (!profiles) profiles.emplace(kPanelWidth, kPanelHeight);
      save(profiles->draw(s), "profile_" + label + ".png");
    }
    if (profile_only && scan0.has_gas) {
      // no maps and no orbit frames over gas
    } else if (!scan.has_gas) {
      if (s.points.count > 0)
        save(frames.orbits(maps::group_view(s.points, "point_masses"), ts,
                           frame_info(s, scan, o.axis)),
             prefix + label + ".png");
    } else if (s.gas.count > 0 && o.mode == maps::Mode::view3d) {
      std::vector<std::array<double, 3>> uvw;
      widen(range, any, maps::particle_values(s, o, uvw), o.log);
      title = maps::field_title(s, o);
    } else if (s.gas.count > 0) {
      maps::GasMap g = maps::gas_map(s, o, scan, *kernel);
      if (g.grid) {
        const fs::path p = out.vtk_dir / (prefix + label + ".vti");
        write_vti(p, *g.grid, o.field);
        out.summary.vtk_files.push_back(p);
      }
      const bool volume = o.mode == maps::Mode::volume;
      widen(range, any, volume ? g.grid->v : g.map.v, o.log);
      title = volume ? maps::field_title(s, o) : g.title;
      if (keep && !volume) cache.push_back(std::move(g.map));
    }
    if (scan.has_gas) points.push_back(s.points);
    tick(k, label);
  }
  if (o.range) range = {o.range->first, o.range->second, o.log};

  // Pass 2: gas frames with one colour range for the whole run.
  if (scan.has_gas) {
    std::size_t c = 0;
    const bool in3d = o.mode == maps::Mode::view3d || o.mode == maps::Mode::volume;
    for (std::size_t k = 0; k < n && in3d; ++k) {
      // 3D views: the camera turns by camera_orbit_deg over the run.
      const io::Snapshot s = io::read_snapshot(snapshots[k]);
      if (s.gas.count == 0) continue;
      const Camera3D camera{scan.w0, o.camera_orbit_deg * double(k) / double(n),
                            o.camera_elevation_deg};
      const ParticleGroupView pv = maps::group_view(points[k], "point_masses");
      const ParticleGroupView* pts = points[k].count ? &pv : nullptr;
      const FrameInfo info = frame_info(s, scan, o.axis);
      if (o.mode == maps::Mode::volume) {
        const maps::GasMap g = maps::gas_map(s, o, scan, *kernel);
        save(frames.volume(*g.grid, range, o.cmap, title, info, camera, pts, ts),
             prefix + scan.labels[k] + ".png");
      } else {
        std::vector<std::array<double, 3>> uvw;
        const std::vector<double> values = maps::particle_values(s, o, uvw);
        save(frames.particles3d(uvw, values, range, o.cmap, title, info, camera, pts, ts),
             prefix + scan.labels[k] + ".png");
      }
      tick(n + k, scan.labels[k]);
    }
    for (std::size_t k = 0; k < n && !in3d; ++k) {
      maps::Map2D map;
      if (keep) {
        if (c >= cache.size()) break;
        map = std::move(cache[c++]);
      } else {
        const io::Snapshot s = io::read_snapshot(snapshots[k]);
        if (s.gas.count == 0) continue;
        map = maps::gas_map(s, o, scan, *kernel).map;
      }
      io::Snapshot meta;  // time and units for the labels
      meta.time = scan.times[k];
      meta.units = scan.units;
      const ParticleGroupView pv = maps::group_view(points[k], "point_masses");
      save(frames.map(map, range, o.cmap, title, points[k].count ? &pv : nullptr, ts,
                      frame_info(meta, scan, o.axis)),
           prefix + scan.labels[k] + ".png");
      tick(n + k, scan.labels[k]);
    }
  }

  if (o.vtk) {
    write_pvd(out.dir / "snapshots.pvd", out.pvd);
    out.summary.vtk_files.push_back(out.dir / "snapshots.pvd");
    if (!ts.body_names.empty() && !ts.position.empty()) {
      write_orbits_vtp(out.dir / "orbits.vtp", ts);
      out.summary.vtk_files.push_back(out.dir / "orbits.vtp");
    }
  }
  if (fs::exists(ts_path)) {
    FrameRenderer charts(kPlotWidth, kPlotHeight);
    detail::write_run_plots(charts, ts, scan.units, out.dir, out.summary.pictures);
  }
  if (o.movie) {
    const fs::path movie = out.dir / "movie.mp4";
    if (auto why = detail::encode_movie(out.dir, prefix, movie, 10)) {
      out.summary.notes.push_back(*why);
      std::fprintf(stderr, "render: %s\n", why->c_str());
    } else {
      out.summary.movie = movie;
    }
  }
  if (progress) progress->finish(passes * n, double(passes * n));
  return out.summary;
}

}  // namespace orbita::render
