// Timed driver: the Evrard collapse of scenes/evrard_collapse.toml to t = 3 at the resolution of
// the Phantom reference (10,659 particles; Phantom on this machine kind, 2 threads: 172 s, 817
// steps, |dE/E| = 5.1e-3). Prints wall time, steps (blocks with individual time steps),
// substeps (force evaluations), particle updates (sum over substeps of the active particles),
// time per particle update, |dE/E| at t_end and its maximum (sampled every 0.1), and the phase
// timers.
//   bench_sim [n_particles=10659] [t_end=3] [scene=PATH] [key=value overrides of the scene...]
// e.g. bench_sim 10659 3 integrator.individual_timesteps=false for global steps.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>

#include "orbita/core/config.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"

int main(int argc, char** argv) {
  using namespace orbita;
  const double n = argc > 1 ? std::atof(argv[1]) : 10659;
  const double t_end = argc > 2 ? std::atof(argv[2]) : 3.0;
  // Another gravity scene (cloud, disc) may be timed with scene=PATH as the third argument.
  std::filesystem::path scene =
      std::filesystem::path(__FILE__).parent_path() / "../../scenes/evrard_collapse.toml";
  int first = 3;
  if (argc > 3 && std::string(argv[3]).rfind("scene=", 0) == 0)
    scene = std::string(argv[3]).substr(6), first = 4;
  Config cfg = Config::load(scene);
  cfg.set("setup.n_particles=" + std::to_string(static_cast<long>(n)));
  for (int k = first; k < argc; ++k) cfg.set(argv[k]);
  Section root = cfg.root();
  root.string("title", "");
  root.section("run").number("t_end", 3.0);
  root.section("output").string("dir", "");
  root.section("output").number("snapshot_every", 0.05);
  auto sys = sim::make_gas_system(root);
  cfg.finish();
  const double E0 = sys->conserved().total();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu0 =
      std::clock();  // process CPU time, all threads: honest on a shared machine
  double max_err = 0, next_check = 0.1;
  while (sys->time() < t_end) {
    sys->step(std::min(t_end, next_check));
    if (sys->time() >= next_check - 1e-12) {
      const double e = std::abs(sys->conserved().total() - E0) / std::abs(E0);
      max_err = std::max(max_err, e);
      next_check += 0.1;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double err = std::abs(sys->conserved().total() - E0) / std::abs(E0);
  const auto& in = *sys;
  const double updates = static_cast<double>(in.particle_updates());
  std::printf("%s, N = %zu, to t = %.2f\n", scene.stem().c_str(), sys->gas().size(), t_end);
  std::printf(
      "  wall time          %.1f s   (Phantom 172 s, target <= 115 s at N = 10659, t = 3)\n", wall);
  std::printf("  CPU time           %.1f s   (all threads)\n", cpu);
  std::printf("  steps (blocks)     %llu      (Phantom 817)\n",
              static_cast<unsigned long long>(sys->steps()));
  std::printf("  substeps           %llu\n", static_cast<unsigned long long>(in.substeps()));
  std::printf("  particle updates   %.4g  (%.1f per particle)\n", updates,
              updates / sys->gas().size());
  std::printf("  per particle-update %.2f us  (Phantom 19.7 us per particle-step)\n",
              1e6 * wall / updates);
  std::printf("  |dE/E| at t_end    %.3e (Phantom 5.1e-3), max over t %.3e\n", err, max_err);
  const auto* led = sys->accretion_ledger();
  std::printf("  point masses       %zu (%llu gas particles accreted)\n", sys->bodies().size(),
              static_cast<unsigned long long>(led ? led->accreted : 0));
  for (const auto& m : sys->take_messages()) std::printf("    %s\n", m.c_str());
  for (const auto& [name, t] : sys->timers().phases())
    std::printf("  %-18s %.1f s\n", name.c_str(), t);
  return 0;
}
