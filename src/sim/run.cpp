// The run loop: step, record a time-series row, write snapshots on schedule, report progress.
#include "orbita/sim/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/core/progress.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/sim/diagnostics.hpp"

namespace orbita::sim {

namespace {

// Output state of one run: where files go and what has been written.
class Output {
 public:
  Output(Scene& s, std::filesystem::path dir, bool resume)
      : scene_(s), dir_(std::move(dir)), initial_ids_(s.model->bodies().id) {
    std::filesystem::create_directories(dir_);
    const auto bodies = s.model->bodies();
    series_ =
        std::make_unique<io::TimeseriesWriter>(dir_ / "timeseries.h5", s.units, bodies.name,
                                               s.config.resolved_toml(), resume, s.model->time());
  }

  void snapshot(std::uint64_t step) {
    const GasParticles gas = scene_.model->gas();
    const PointMasses bodies = scene_.model->bodies();
    io::SnapshotContent c;
    c.time = scene_.model->time();
    c.step = step;
    c.index = next_index_;
    c.units = scene_.units;
    c.parameters = scene_.config.resolved_flat();
    c.scene_toml = scene_.config.resolved_toml();
    c.gas = gas.view();
    c.points = bodies.view();
    c.point_names = bodies.name;
    c.domain = scene_.model->domain();
    if (scene_.output.checkpoint) {
      c.checkpoint = scene_.model->save();
      c.checkpoint["orbita_step"] = {static_cast<double>(step)};
    }
    io::write_snapshot(io::snapshot_path(dir_, next_index_), c);
    ++next_index_;
    series_->flush();
  }

  void row() {
    const Conserved d = scene_.model->diagnostics();
    if (!std::isfinite(d.total()))
      throw RunError(fmt::format("non-finite energy at t = {} (the run has diverged)", d.time));
    series_->append(d);
    if (!initial_ids_.empty())
      series_->append(orbits_row(d.time, scene_.model->bodies(), initial_ids_));
    if (!have_e0_) {
      e0_ = d.total();
      have_e0_ = true;
    } else if (e0_ != 0) {
      max_de_ = std::max(max_de_, std::abs((d.total() - e0_) / e0_));
    }
  }

  void set_next_index(std::size_t i) { next_index_ = i; }
  std::size_t written() const { return next_index_; }
  double max_energy_error() const { return max_de_; }
  void flush() { series_->flush(); }

 private:
  Scene& scene_;
  std::filesystem::path dir_;
  std::vector<std::uint64_t> initial_ids_;
  std::unique_ptr<io::TimeseriesWriter> series_;
  std::size_t next_index_ = 0;
  bool have_e0_ = false;
  double e0_ = 0, max_de_ = 0;
};

// Restores the model from the newest snapshot that carries a checkpoint; returns its step.
std::uint64_t resume_from(Scene& s, const std::filesystem::path& dir, std::size_t& next_index) {
  const auto snaps = io::list_snapshots(dir);
  for (auto it = snaps.rbegin(); it != snaps.rend(); ++it) {
    io::Snapshot snap = io::read_snapshot(*it);
    if (snap.checkpoint.empty()) continue;
    const auto step = static_cast<std::uint64_t>(snap.checkpoint.at("orbita_step").at(0));
    snap.checkpoint.erase("orbita_step");
    s.model->restore(snap.checkpoint);
    next_index = static_cast<std::size_t>(std::distance(snaps.begin(), it.base()));
    return step;
  }
  throw InputError("--resume: no snapshot with a checkpoint in " + dir.string());
}

}  // namespace

RunSummary run(Scene& scene, const RunControl& control) {
  const auto wall0 = std::chrono::steady_clock::now();
  const RunOptions& opt = scene.run;
  const OutputOptions& output = scene.output;
  Model& model = *scene.model;
  const auto dir = control.out_override.empty() ? output.dir : control.out_override;

  std::uint64_t step = 0;
  std::size_t next_index = 0;
  if (control.resume) step = resume_from(scene, dir, next_index);
  Output out(scene, dir, control.resume);
  out.set_next_index(next_index);
  if (!control.resume) {
    out.row();
    out.snapshot(step);
  }

  // Snapshots are due at multiples of snapshot_every (and at t_end); an interrupted run's extra
  // snapshot does not shift the schedule. The tolerance absorbs round-off in the time sum.
  const double eps = 1e-12 * std::max(1.0, opt.t_end);
  auto due_after = [&](double t) {
    const double k = std::floor(t / output.snapshot_every + 1e-9) + 1;
    return std::min(opt.t_end, k * output.snapshot_every);
  };
  double t_next = due_after(model.time());
  double t_last_snapshot = model.time();
  auto snapshot = [&] {
    out.snapshot(step);
    t_last_snapshot = model.time();
    t_next = due_after(model.time());
  };
  const auto max_steps = static_cast<std::uint64_t>(opt.max_steps);
  Progress progress("run", opt.t_end, control.log);
  progress.update(step, model.time());
  while (model.time() < opt.t_end - eps && (max_steps == 0 || step < max_steps)) {
    model.step(t_next);
    ++step;
    if (step % static_cast<std::uint64_t>(output.timeseries_every) == 0) out.row();
    if (model.time() >= t_next - eps) snapshot();
    for (const auto& m : model.take_messages())
      std::fprintf(control.log, "%s[t = %.6g] %s\n", progress.is_terminal() ? "\r\033[K" : "",
                   model.time(), m.c_str());
    progress.update(step, model.time());
    if (control.stop && control.stop->load()) {
      if (model.time() != t_last_snapshot) snapshot();
      out.flush();
      progress.finish(step, model.time());
      throw Interrupted(
          fmt::format("interrupted at step {}, t = {:.6g}; state saved in {} "
                      "(continue with --resume)",
                      step, model.time(), dir.string()));
    }
  }
  if (model.time() != t_last_snapshot || out.written() == 0) snapshot();
  out.flush();
  progress.finish(step, model.time());

  RunSummary sum;
  sum.steps = step;
  sum.time = model.time();
  sum.snapshots = out.written();
  sum.out_dir = dir;
  sum.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  sum.energy_error = out.max_energy_error();
  return sum;
}

}  // namespace orbita::sim
