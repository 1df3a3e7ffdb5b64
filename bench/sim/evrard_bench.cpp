// Timed driver: the Evrard collapse of scenes/evrard_collapse.toml to t = 3 at the resolution of
// the Phantom reference (10,659 particles; Phantom on this machine kind, 2 threads: 172 s, 817
// steps, |dE/E| = 5.1e-3). Prints wall time, steps, time per particle-step, |dE/E| at t = 3
// and its maximum, and the phase timers.
//   bench_sim [n_particles=10659] [t_end=3] [key=value overrides of the scene...]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "orbita/sim/coupling/coupled_model.hpp"
#include "orbita/core/config.hpp"

int main(int argc, char** argv) {
  using namespace orbita;
  const double n = argc > 1 ? std::atof(argv[1]) : 10659;
  const double t_end = argc > 2 ? std::atof(argv[2]) : 3.0;
  Config cfg = Config::load(std::filesystem::path(__FILE__).parent_path() / "../../scenes/evrard_collapse.toml");
  cfg.set("setup.n_particles=" + std::to_string(static_cast<long>(n)));
  for (int k = 3; k < argc; ++k) cfg.set(argv[k]);
  Section root = cfg.root();
  root.string("title", "");
  root.section("run").number("t_end", 3.0);
  root.section("output").string("dir", "");
  root.section("output").number("snapshot_every", 0.05);
  auto model = sim::coupling::make_coupled_model(root, UnitSystem{});
  cfg.finish();
  const double E0 = model->diagnostics().energy_total();
  const auto start = std::chrono::steady_clock::now();
  double max_err = 0, next_check = 0.1;
  std::size_t steps = 0;
  const std::size_t n_gas = model->gas().size();
  while (model->time() < t_end) {
    model->step(std::min(t_end, next_check));
    ++steps;
    if (model->time() >= next_check - 1e-12) {
      const double e = std::abs(model->diagnostics().energy_total() - E0) / std::abs(E0);
      max_err = std::max(max_err, e);
      next_check += 0.1;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double err = std::abs(model->diagnostics().energy_total() - E0) / std::abs(E0);
  std::printf("Evrard collapse, N = %zu, to t = %.2f\n", n_gas, t_end);
  std::printf("  wall time          %.1f s   (Phantom 172 s, target <= 115 s at N = 10659, t = 3)\n", wall);
  std::printf("  steps              %zu      (Phantom 817)\n", steps);
  std::printf("  per particle-step  %.2f us  (Phantom 19.7 us)\n", 1e6 * wall / (steps * double(n_gas)));
  std::printf("  |dE/E| at t_end    %.3e (Phantom 5.1e-3), max over t %.3e\n", err, max_err);
  for (const auto& [name, t] : model->timers().phases()) std::printf("  %-18s %.1f s\n", name.c_str(), t);
  return 0;
}
