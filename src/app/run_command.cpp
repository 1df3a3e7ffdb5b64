// `orbita run` and `orbita check`.
#include <fmt/format.h>
#include <omp.h>

#include "commands.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::app {

int run_command(const RunArgs& a) {
  if (a.threads > 0) omp_set_num_threads(a.threads);
  sim::Scene scene = sim::load_scene(a.scene, a.sets);
  const auto dir = a.out.empty() ? scene.output.dir : a.out;
  fmt::print(stderr, "orbita: running {} to t = {} ({} threads) -> {}\n", a.scene.string(),
             scene.run.t_end, omp_get_max_threads(), dir.string());
  sim::RunControl control;
  control.out_override = a.out;
  control.resume = a.resume;
  control.stop = a.stop;
  const sim::RunSummary s = sim::run(scene, control);
  fmt::print(stderr, "orbita: {} steps to t = {:.6g} ({:.6g} {}) in {:.2f} s; {} snapshots\n",
             s.steps, s.time, scene.units.display_time(s.time), scene.units.display_time_label,
             s.wall_seconds, s.snapshots);
  fmt::print(stderr, "orbita: max |dE/E0| = {:.3e} over the time series\n", s.energy_error);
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
