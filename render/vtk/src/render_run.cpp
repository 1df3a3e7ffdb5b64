// `orbita render RUN_DIR`: the orchestration (see render_run.hpp for the files written). A first
// pass over the snapshots writes the VTK files, N-body frames and profiles and computes the gas
// maps with their common colour range; a second pass draws the gas frames in that range.
#include "orbita/render/render_run.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>

#include "damage.hpp"
#include "galaxy_outputs.hpp"
#include "map_outputs.hpp"
#include "movie.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/core/progress.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/field_names.hpp"
#include "orbita/maps/gas_map.hpp"
#include "orbita/maps/group_view.hpp"
#include "orbita/maps/projected_kernel.hpp"
#include "orbita/maps/radial_profile.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/maps/shock_tube.hpp"
#include "orbita/maps/snapshot_check.hpp"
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
  struct Part {
    const io::ParticleGroup* group;
    const char *file, *kind;
  };
  const Part groups[] = {{&s.gas, "gas", "gas"},
                         {&s.points, "points", "point_masses"},
                         {&s.dark_matter, "dark_matter", "dark_matter"},
                         {&s.stars, "stars", "stars"}};
  for (int part = 0; part < 4; ++part) {
    const auto& [g, name, kind] = groups[part];
    if (g->count == 0) continue;
    const std::string file = std::string(name) + "_" + label + ".vtu";
    write_vtu(out.vtk_dir / file, maps::group_view(*g, kind));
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

// One `orbita render`: the run's inputs and view, the renderers, and what the first pass hands
// to the second (cached maps, point masses, colour range and title).
class RunRenderer {
 public:
  // Checks the options and the run, scans the run (reporting damaged snapshots), creates the
  // output directories and makes the off-screen context.
  RunRenderer(const fs::path& run_dir, const RenderOptions& o);
  RenderSummary run();

 private:
  void read_timeseries();
  std::optional<io::Snapshot> load(std::size_t k);
  void damaged(const fs::path& path, const std::string& why);
  void first_pass(std::size_t k);
  void first_pass_gas(const io::Snapshot& s, std::size_t k);
  void frames_3d();
  void frames_2d();
  void finish();
  void save(const maps::RgbImage& img, const std::string& name, bool frame = false);
  // Starts a message on a line of its own when the progress line is being redrawn in place.
  const char* newline() const { return progress_ && progress_->is_terminal() ? "\n" : ""; }
  void tick(std::size_t k, const std::string& what) {
    if (progress_) progress_->update(k + 1, double(k + 1), what);
  }

  RenderOptions o_;  // with the field name resolved against the run's gas
  fs::path run_dir_, ts_path_;
  io::Timeseries ts_;
  Outputs out_;
  maps::RunScan scan0_;  // as scanned
  maps::RunScan scan_;   // as drawn: no gas with --mode profile
  bool profile_only_ = false;
  std::string prefix_;
  std::size_t n_ = 0, passes_ = 1;
  std::optional<FrameRenderer> frames_;
  std::optional<detail::ProfilePlotter> profiles_;
  std::optional<Progress> progress_;
  std::optional<maps::ProjectedKernel> kernel_;
  std::optional<detail::MapOutputs> map_outputs_;
  std::optional<detail::GalaxyOutputs> galaxy_;    // from the first galaxy snapshot
  bool keep_ = false;                              // maps cached between the passes
  std::vector<std::optional<maps::Map2D>> cache_;  // the maps of pass 1, when kept
  std::vector<io::ParticleGroup> points_;          // small: kept for the overlays of pass 2
  std::vector<char> ok_;                           // snapshot k read and drawn in pass 1
  std::vector<fs::path> frames_written_;           // the movie's frames, in order
  std::string title_;
  maps::ColourScale range_{};
  bool any_ = false;  // range_ holds a map's values
};

RunRenderer::RunRenderer(const fs::path& run_dir, const RenderOptions& o)
    : o_(o), run_dir_(run_dir) {
  validate(o);
  if (!fs::is_directory(run_dir)) throw InputError("render: no run directory " + run_dir.string());
  const std::vector<fs::path> listed = io::list_snapshots(run_dir);
  if (listed.empty()) throw InputError("render: no snapshot_NNNN.h5 in " + run_dir.string());
  out_.summary.snapshots = listed.size();
  read_timeseries();

  scan0_ = maps::scan_run(listed, ts_, o.axis,
                          [this](const fs::path& p, const std::string& why) { damaged(p, why); });
  n_ = scan0_.snapshots.size();
  if (n_ == 0)
    throw InputError("render: none of the " + std::to_string(listed.size()) + " snapshots in " +
                     run_dir.string() + " could be read");
  // --mode profile draws only the profiles: the gas maps are skipped as if there were no gas
  // (N-body frames of the point masses are still drawn).
  profile_only_ = o.mode == maps::Mode::profile;
  scan_ = scan0_;
  if (profile_only_) scan_.has_gas = false;
  // The field the user named, as the gas calls it (field_names.hpp: any case, SPLASH aliases).
  if (scan_.has_gas) o_.field = maps::resolve_field(scan_.gas_fields, o_.field);

  out_.dir = run_dir / "render";
  out_.vtk_dir = out_.dir / "vtk";
  make_dir(out_.dir);
  if (o.vtk || o.mode == maps::Mode::grid || o.mode == maps::Mode::volume) make_dir(out_.vtk_dir);
  if (scan_.has_gas) map_outputs_.emplace(out_.dir, o_);

  prefix_ = frame_prefix(o_, scan_.has_gas);
  // Gas frames get a side panel for the colour bar.
  const int panel = scan_.has_gas ? 2 * std::max(48, o.resolution / 8) : 0;
  frames_.emplace(o.resolution + panel, o.resolution);
  passes_ = scan_.has_gas ? 2 : 1;
  if (!o.quiet) progress_.emplace(Progress::counting("render", "frame", passes_ * n_, stderr, 2.0));
  if (scan_.has_gas) kernel_.emplace(scan_.kernel);
  keep_ = n_ * std::size_t(o.resolution) * o.resolution * sizeof(double) <= kMapCacheBytes;
  cache_.resize(n_);
  points_.resize(n_);
  ok_.assign(n_, 1);
}

// A damaged time series costs the charts and trails, not the pictures.
void RunRenderer::read_timeseries() {
  ts_path_ = run_dir_ / "timeseries.h5";
  if (!fs::exists(ts_path_)) return;
  try {
    ts_ = io::read_timeseries(ts_path_);
  } catch (const std::exception& e) {
    ts_ = {};
    const DamagedFile d{ts_path_, detail::without_path(maps::exception_reason(e), ts_path_)};
    std::fprintf(stderr, "%srender: damaged time series %s: %s; no charts or orbit trails\n",
                 newline(), ts_path_.c_str(), d.reason.c_str());
    out_.summary.damaged_timeseries = d;
  }
}

void RunRenderer::damaged(const fs::path& path, const std::string& why) {
  const std::string r = detail::without_path(why, path);
  std::fprintf(stderr, "%srender: skipping damaged snapshot %s: %s\n", newline(),
               path.string().c_str(), r.c_str());
  out_.summary.damaged.push_back({path, r});
}

// Snapshot k read for a pass, or nullopt (reported) when it cannot be read or drawn.
std::optional<io::Snapshot> RunRenderer::load(std::size_t k) {
  const fs::path& path = scan_.snapshots[k];
  std::string why;
  try {
    io::Snapshot s = io::read_snapshot(path);
    why = maps::snapshot_damage(s);
    // A later snapshot may lack the field the first one has (a dataset missing).
    if (why.empty() && scan_.has_gas && s.gas.count > 0)
      maps::resolve_field(maps::field_entries(maps::group_view(s.gas, "gas")), o_.field);
    if (why.empty()) return s;
  } catch (const std::exception& e) {
    why = maps::exception_reason(e);
  }
  damaged(path, why);
  return std::nullopt;
}

void RunRenderer::save(const maps::RgbImage& img, const std::string& name, bool frame) {
  const fs::path p = out_.dir / name;
  write_png(p, img);
  out_.summary.pictures.push_back(p);
  if (frame) frames_written_.push_back(p);
}

RenderSummary RunRenderer::run() {
  // Pass 1: VTK files, N-body frames, gas maps and their common colour range.
  for (std::size_t k = 0; k < n_; ++k) first_pass(k);
  if (o_.range) range_ = {o_.range->first, o_.range->second, o_.log};
  // Pass 2: gas frames with one colour range for the whole run.
  if (scan_.has_gas) {
    if (o_.mode == maps::Mode::view3d || o_.mode == maps::Mode::volume)
      frames_3d();
    else
      frames_2d();
  }
  finish();
  return out_.summary;
}

void RunRenderer::first_pass(std::size_t k) {
  const std::string& label = scan_.labels[k];
  const std::optional<io::Snapshot> read = load(k);
  if (!read) {
    ok_[k] = 0;
    tick(k, label);
    return;
  }
  const io::Snapshot& s = *read;
  if (o_.vtk) write_particles(s, label, out_);
  // Profiles: always for shock tubes (their maps say little), on request for any gas run.
  if (s.gas.count > 0 && (profile_only_ || maps::is_shock_tube(s))) {
    if (!profiles_) profiles_.emplace(kPanelWidth, kPanelHeight);
    save(profiles_->draw(s), "profile_" + label + ".png", profile_only_);
  }
  // Radial profiles of centred runs (Sedov, toy star, collapses), in every mode.
  if (s.gas.count > 0 && maps::is_centred_run(s)) {
    if (!profiles_) profiles_.emplace(kPanelWidth, kPanelHeight);
    save(profiles_->draw(maps::radial_profile(s), detail::time_label(s)),
         "radial_profile_" + label + ".png");
  }
  if (profile_only_ && scan0_.has_gas) {
    // no maps and no orbit frames over gas
  } else if (!scan_.has_gas) {
    if (s.points.count > 0)
      save(frames_->orbits(maps::group_view(s.points, "point_masses"), ts_,
                           frame_info(s, scan_, o_.axis)),
           prefix_ + label + ".png", true);
  } else if (s.gas.count > 0) {
    first_pass_gas(s, k);
  }
  if (scan_.has_gas) points_[k] = s.points;
  if (maps::is_galaxy(s)) {
    if (!galaxy_) galaxy_.emplace(out_.dir, o_.resolution, o_.analytic_rotation);
    galaxy_->draw(s, label, out_.summary.pictures);
  }
  tick(k, label);
}

// The colour range and title of a gas snapshot; its map (kept when small), map data and grid.
void RunRenderer::first_pass_gas(const io::Snapshot& s, std::size_t k) {
  const std::string& label = scan_.labels[k];
  if (o_.mode == maps::Mode::view3d) {
    std::vector<std::array<double, 3>> uvw;
    widen(range_, any_, maps::particle_values(s, o_, uvw), o_.log);
    title_ = maps::field_title(s, o_);
    return;
  }
  maps::GasMap g = maps::gas_map(s, o_, scan_, *kernel_);
  if (g.grid) {
    const fs::path p = out_.vtk_dir / (prefix_ + label + ".vti");
    write_vti(p, *g.grid, o_.field);
    out_.summary.vtk_files.push_back(p);
  }
  if (map_outputs_->enabled())
    map_outputs_->write(detail::map_file(g, s, o_, scan_, scan_.snapshots[k]), label,
                        out_.summary.map_files);
  const bool volume = o_.mode == maps::Mode::volume;
  widen(range_, any_, volume ? g.grid->v : g.map.v, o_.log);
  title_ = volume ? maps::field_title(s, o_) : g.title;
  if (keep_ && !volume) cache_[k] = std::move(g.map);
}

// 3D views: the camera turns by camera_orbit_deg over the run.
void RunRenderer::frames_3d() {
  for (std::size_t k = 0; k < n_; ++k) {
    if (!ok_[k]) continue;
    const std::optional<io::Snapshot> read = load(k);
    if (!read) {
      ok_[k] = 0;
      continue;
    }
    const io::Snapshot& s = *read;
    if (s.gas.count == 0) continue;
    const Camera3D camera{scan_.w0, o_.camera_orbit_deg * double(k) / double(n_),
                          o_.camera_elevation_deg};
    const ParticleGroupView pv = maps::group_view(points_[k], "point_masses");
    const ParticleGroupView* pts = points_[k].count ? &pv : nullptr;
    const FrameInfo info = frame_info(s, scan_, o_.axis);
    if (o_.mode == maps::Mode::volume) {
      const maps::GasMap g = maps::gas_map(s, o_, scan_, *kernel_);
      save(frames_->volume(*g.grid, range_, o_.cmap, title_, info, camera, pts, ts_),
           prefix_ + scan_.labels[k] + ".png", true);
    } else {
      std::vector<std::array<double, 3>> uvw;
      const std::vector<double> values = maps::particle_values(s, o_, uvw);
      save(frames_->particles3d(uvw, values, range_, o_.cmap, title_, info, camera, pts, ts_),
           prefix_ + scan_.labels[k] + ".png", true);
    }
    tick(n_ + k, scan_.labels[k]);
  }
}

// Maps: from the cache of pass 1, or computed again when they were too large to keep.
void RunRenderer::frames_2d() {
  for (std::size_t k = 0; k < n_; ++k) {
    if (!ok_[k]) continue;
    maps::Map2D map;
    if (keep_) {
      if (!cache_[k]) continue;  // no gas in this snapshot
      map = std::move(*cache_[k]);
      cache_[k].reset();
    } else {
      const std::optional<io::Snapshot> s = load(k);
      if (!s) {
        ok_[k] = 0;
        continue;
      }
      if (s->gas.count == 0) continue;
      map = maps::gas_map(*s, o_, scan_, *kernel_).map;
    }
    io::Snapshot meta;  // time and units for the labels
    meta.time = scan_.times[k];
    meta.units = scan_.units;
    const ParticleGroupView pv = maps::group_view(points_[k], "point_masses");
    save(frames_->map(map, range_, o_.cmap, title_, points_[k].count ? &pv : nullptr, ts_,
                      frame_info(meta, scan_, o_.axis)),
         prefix_ + scan_.labels[k] + ".png", true);
    tick(n_ + k, scan_.labels[k]);
  }
}

// The run's files: .pvd files and orbits .vtp, time-series charts, movie.
void RunRenderer::finish() {
  if (o_.vtk) {
    write_pvd(out_.dir / "snapshots.pvd", out_.pvd);
    out_.summary.vtk_files.push_back(out_.dir / "snapshots.pvd");
    if (!ts_.body_names.empty() && !ts_.position.empty()) {
      write_orbits_vtp(out_.dir / "orbits.vtp", ts_);
      out_.summary.vtk_files.push_back(out_.dir / "orbits.vtp");
    }
  }
  if (map_outputs_) map_outputs_->finish(out_.summary.map_files);
  if (fs::exists(ts_path_) && !out_.summary.damaged_timeseries) {
    FrameRenderer charts(kPlotWidth, kPlotHeight);
    detail::write_run_plots(charts, ts_, scan_.units, out_.dir, out_.summary.pictures);
  }
  if (o_.movie) {
    const fs::path movie = out_.dir / "movie.mp4";
    if (auto why = detail::encode_movie(frames_written_, movie, 10)) {
      out_.summary.notes.push_back(*why);
      std::fprintf(stderr, "%srender: %s\n", newline(), why->c_str());
    } else {
      out_.summary.movie = movie;
    }
  }
  // Galaxy runs get their movie without being asked.
  if (galaxy_ && !galaxy_->movie_frames().empty()) {
    const fs::path movie = out_.dir / "galaxy_movie.mp4";
    if (auto why = detail::encode_movie(galaxy_->movie_frames(), movie, 10)) {
      out_.summary.notes.push_back("galaxy movie: " + *why);
      std::fprintf(stderr, "%srender: galaxy movie: %s\n", newline(), why->c_str());
    } else {
      out_.summary.galaxy_movie = movie;
    }
  }
  if (progress_) progress_->finish(passes_ * n_, double(passes_ * n_));
}

}  // namespace

RenderSummary render_run(const fs::path& run_dir, const RenderOptions& o) {
  RunRenderer r(run_dir, o);
  return r.run();
}

}  // namespace orbita::render
