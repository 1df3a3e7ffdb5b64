// The run loop: step, check the state, record a time-series row, write snapshots on schedule and
// checkpoint files on the wall clock, report progress.
#include "orbita/sim/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "orbita/core/errors.hpp"
#include "orbita/core/particle_budget.hpp"
#include "orbita/core/progress.hpp"
#include "orbita/sim/health_check.hpp"
#include "output/run_output.hpp"
#include "restart/resume.hpp"

namespace orbita::sim {

namespace {

using Clock = std::chrono::steady_clock;

// Checkpoint files every `every` seconds of wall time (0: never).
class WallSchedule {
 public:
  explicit WallSchedule(double every) : every_(every), last_(Clock::now()) {}
  bool due() {
    if (every_ <= 0) return false;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < every_) return false;
    last_ = now;
    return true;
  }

 private:
  double every_;
  Clock::time_point last_;
};

// Stops the run (RunError from out.fail) when the state has gone bad.
void check_state(const Model& model, RunOutput& out, std::uint64_t step) {
  if (auto fault = model.find_fault()) out.fail(step, fault->describe());
}

}  // namespace

RunSummary run(Scene& scene, const RunControl& control) {
  const auto wall0 = Clock::now();
  const RunOptions& opt = scene.run;
  const OutputOptions& output = scene.output;
  Model& model = *scene.model;
  const par::Comm& comm = *scene.comm;
  const auto dir = control.out_override.empty() ? output.dir : control.out_override;
  check_output_dir(dir, output, control);
  for (const auto& note : scene.notes) fmt::print(control.log, "orbita: {}\n", note);

  std::uint64_t step = 0;
  std::optional<ResumePoint> resumed;
  if (control.resume) resumed = resume_from(model, dir, control.log);
  RunOutput out(scene, dir, control.resume, control.log);
  if (resumed) {
    step = resumed->from.step;
    out.set_resumed(resumed->from, resumed->next_index, resumed->e0);
    if (out.fresh_series()) out.row(step);
  } else {
    out.row(step);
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
  WallSchedule wall(output.checkpoint_every_wall);
  const auto max_steps = static_cast<std::uint64_t>(opt.max_steps);
  const auto every = static_cast<std::uint64_t>(output.timeseries_every);
  Progress progress("run", opt.t_end, control.log);
  progress.update(step, model.time());
  const auto loop0 = Clock::now();
  const std::uint64_t updates0 = model.particle_steps();
  while (model.time() < opt.t_end - eps && (max_steps == 0 || step < max_steps)) {
    model.step(t_next);
    ++step;
    check_state(model, out, step);
    if (step % every == 0)
      out.row(step);
    else
      out.check_energy(step);
    if (model.time() >= t_next - eps) snapshot();
    // Decisions from the clock or a signal are rank 0's, so that every rank takes them.
    if (comm.root_says(wall.due())) out.checkpoint_file(step);
    for (const auto& m : model.take_messages())
      std::fprintf(control.log, "%s[t = %.6g] %s\n", progress.is_terminal() ? "\r\033[K" : "",
                   model.time(), m.c_str());
    progress.update(step, model.time());
    if (comm.root_says(control.stop && control.stop->load())) {
      if (model.time() != t_last_snapshot) snapshot();
      // Snapshots without their checkpoint (output.checkpoint = false): a checkpoint file.
      if (!out.last_checkpoint() || out.last_checkpoint()->step != step) out.checkpoint_file(step);
      out.flush();
      progress.finish(step, model.time());
      throw Interrupted(fmt::format("interrupted at step {}, t = {:.6g}; state saved in {}", step,
                                    model.time(), out.last_checkpoint()->file.string()));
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
  sum.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  sum.energy_error = out.max_energy_error();
  sum.particle_steps = model.particle_steps() - updates0;
  sum.step_seconds = std::chrono::duration<double>(Clock::now() - loop0).count();
  sum.particles = model.particle_count();
  sum.peak_resident_bytes = peak_resident_bytes();
  return sum;
}

}  // namespace orbita::sim
