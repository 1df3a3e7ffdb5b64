// `orbita run` and `orbita check`.
#include <fmt/format.h>
#include <omp.h>

#include "commands.hpp"
#include "orbita/core/particle_budget.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::app {

namespace {

// The cost line: particle-steps per second of wall time over the steps, and the peak resident
// memory, also per particle once the libraries' share (resident before the scene) is taken off.
// On several ranks the memory is rank 0's, per particle of its share (it also builds the whole
// set-up and gathers the outputs, so it is the largest).
void print_cost(const sim::RunSummary& s, double resident0, int ranks) {
  const double rate =
      s.step_seconds > 0 ? static_cast<double>(s.particle_steps) / s.step_seconds : 0.0;
  const double peak = s.peak_resident_bytes;
  const double share = static_cast<double>(s.particles) / ranks;
  std::string per;
  if (s.particles > 0 && peak > resident0)
    per = fmt::format(", {:.0f} B per particle above the {:.0f} MiB before the scene",
                      (peak - resident0) / share, resident0 / 1048576.0);
  fmt::print(stderr,
             "orbita: {:.4g} particle-steps per second ({} in {:.2f} s); peak memory {:.3g} "
             "GiB{}{}\n",
             rate, s.particle_steps, s.step_seconds, peak / 1073741824.0,
             ranks > 1 ? " on rank 0" : "", per);
}

}  // namespace

int run_command(const RunArgs& a, std::shared_ptr<const par::Comm> comm) {
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const double resident0 = resident_bytes();  // libraries and the executable, before the scene
  sim::Scene scene = sim::load_scene(a.scene, a.sets, comm);
  const auto dir = a.out.empty() ? scene.output.dir : a.out;
  const int ranks = scene.comm->size();
  // The other ranks' log (progress, messages) goes nowhere; their errors still reach stderr.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> quiet(nullptr, &std::fclose);
  if (!scene.comm->root()) quiet.reset(std::fopen("/dev/null", "w"));
  std::FILE* log = quiet ? quiet.get() : stderr;
  const std::string where =
      ranks > 1 ? fmt::format("{} MPI ranks x {} threads", ranks, omp_get_max_threads())
                : fmt::format("{} threads", omp_get_max_threads());
  fmt::print(log, "orbita: running {} to t = {} ({}) -> {}\n", a.scene.string(), scene.run.t_end,
             where, dir.string());
  sim::RunControl control;
  control.log = log;
  control.out_override = a.out;
  control.resume = a.resume;
  control.stop = a.stop;
  const sim::RunSummary s = sim::run(scene, control);
  const std::string exchange = scene.model->exchange_summary();  // collective
  if (!scene.comm->root()) return 0;
  fmt::print(stderr, "orbita: {} steps to t = {:.6g} ({:.6g} {}) in {:.2f} s; {} snapshots\n",
             s.steps, s.time, scene.units.display_time(s.time), scene.units.display_time_label,
             s.wall_seconds, s.snapshots);
  fmt::print(stderr, "orbita: max |dE/E0| = {:.3e} over the time series\n", s.energy_error);
  print_cost(s, resident0, ranks);
  if (!exchange.empty()) fmt::print(stderr, "orbita: {}\n", exchange);
  for (const auto& [name, secs] : scene.model->timers().phases())
    fmt::print(stderr, "orbita:   {:<16} {:8.3f} s\n", name, secs);
  fmt::print("{}\n", (s.out_dir / "timeseries.h5").string());
  fmt::print("{}\n", s.out_dir.string());
  return 0;
}

int check_command(const CheckArgs& a) {
  sim::Scene scene = sim::load_scene(a.scene, a.sets);
  fmt::print("{}: OK ({} units, t_end = {}, output in {})\n", a.scene.string(), scene.units.name,
             scene.run.t_end, scene.output.dir.string());
  fmt::print("{}", scene.config.resolved_toml());
  return 0;
}

}  // namespace orbita::app
