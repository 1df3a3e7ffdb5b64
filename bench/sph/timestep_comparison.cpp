#include "timestep_comparison.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph::bench {

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void run_one(int n, bool individual, double t_end, int outputs) {
  SphOptions o;
  o.integrator.individual_timesteps = individual;
  SedovParams p;
  p.n_particles = static_cast<double>(n) * n * n;
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  sim::GasSystem sim({o}, sedov_setup(p, o));
  const double E0 = sim.conserved().total();
  double worst = 0;
  int max_bin = 0;
  for (int k = 1; k <= outputs; ++k) {
    const double t_out = t_end * k / outputs;
    while (sim.time() < t_out) {
      sim.step(t_out);
      worst = std::max(worst, std::abs(sim.conserved().total() / E0 - 1.0));
      const auto& h = sim.bin_histogram();
      for (std::size_t b = 0; b < h.size(); ++b)
        if (h[b]) max_bin = std::max(max_bin, static_cast<int>(b));
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double cpu = cpu_seconds() - c0;
  const double updates = static_cast<double>(sim.particle_updates());
  std::printf(
      "  %-10s %8.2f s wall %8.2f s CPU  %5llu blocks %6llu substeps  deepest bin %2d  "
      "%.3e particle updates (%.1f per particle)  %.3e updates/s wall  %.3e per "
      "CPU-s  max |dE/E0| %.2e\n",
      individual ? "individual" : "global", wall, cpu, static_cast<unsigned long long>(sim.steps()),
      static_cast<unsigned long long>(sim.substeps()), individual ? max_bin : 0, updates,
      updates / static_cast<double>(sim.gas().size()), updates / wall, updates / cpu, worst);
  double phases = 0;
  for (const auto& [name, t] : sim.hydro().timers().phases()) {
    std::printf("      %-10s %7.3f s\n", name.c_str(), t);
    phases += t;
  }
  std::printf("      %-10s %7.3f s (integrator loops, limiter, EOS, setup)\n", "rest",
              wall - phases);
  std::fflush(stdout);
}

}  // namespace

void compare_timesteps(int n, int threads, double t_end, int outputs) {
  omp_set_num_threads(threads);
  std::printf(
      "sedov %d^3, %d threads, t = 0 -> %g in %d output intervals (wall time includes "
      "setup and waiting for a core on a shared machine):\n",
      n, threads, t_end, outputs);
  run_one(n, false, t_end, outputs);
  run_one(n, true, t_end, outputs);
}

}  // namespace orbita::sph::bench
