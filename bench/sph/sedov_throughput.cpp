#include "sedov_throughput.hpp"

#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "orbita/kernels/kernels.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph::bench {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Heap bytes in use (glibc: small-block arenas plus mmapped blocks). Unlike the resident set
// size this does not count pages freed by the warm-up run and reused.
double heap_bytes() {
  const struct mallinfo2 mi = mallinfo2();
  return static_cast<double>(mi.uordblks) + static_cast<double>(mi.hblkhd);
}

// Bytes per particle held in GasState arrays (all of them: double, id, active, bin, ticks).
double state_bytes(const GasState& g) {
  double b = 0;
  for (const auto& a : g.named_arrays()) b += sizeof(double) * a.second->size();
  b += sizeof(std::uint64_t) * (g.id.size() + g.tick_begin.size() + g.tick_end.size());
  b += g.active.size() + g.bin.size();
  return b / static_cast<double>(g.size());
}

int auto_steps(double N) {
  return std::clamp(static_cast<int>(std::lround(1e7 / N)), 3, 20);
}

// Advances the blast to t_warm and returns it; prints the cost of getting there.
InitialConditions warm_state(const ThroughputParams& p, int threads) {
  omp_set_num_threads(threads);
  SphOptions o;
  o.kernel = p.kernel;
  o.integrator.individual_timesteps = p.warmup == Warmup::individual;
  SedovParams sp;
  sp.n_particles = static_cast<double>(p.n) * p.n * p.n;
  const auto w0 = Clock::now();
  const double c0 = cpu_seconds();
  InitialConditions ic = sedov_setup(sp, o);
  const double setup = seconds_since(w0);
  sim::GasSystem sim({o}, std::move(ic));
  const double init = seconds_since(w0) - setup;
  std::printf("sedov %d^3: first density/forces:", p.n);
  for (const auto& [name, t] : sim.hydro().timers().phases())
    std::printf(" %s %.2f s", name.c_str(), t);
  std::printf(", %.1f density kernel sums per particle\n",
              static_cast<double>(sim.hydro().density_interactions()) /
                  static_cast<double>(sim.gas().size()));
  const auto& dts = sim.gas().dt_stable;
  const double dt0 = *std::min_element(dts.begin(), dts.end());
  sim.run_to(p.t_warm);
  std::printf(
      "sedov %d^3: setup %.2f s, first density/forces %.2f s, warm-up to t = %g with %s "
      "steps (smallest first step %.2e): %llu steps, %llu substeps, %.1f updates/particle, "
      "%.1f s wall, %.1f s CPU (%d threads)\n",
      p.n, setup, init, p.t_warm, p.warmup == Warmup::individual ? "individual" : "global", dt0,
      static_cast<unsigned long long>(sim.steps()), static_cast<unsigned long long>(sim.substeps()),
      static_cast<double>(sim.particle_updates()) / static_cast<double>(sim.gas().size()),
      seconds_since(w0), cpu_seconds() - c0, threads);
  std::printf("    warm-up phases (including the first pass):");
  double phases = 0;
  for (const auto& [name, t] : sim.hydro().timers().phases()) {
    std::printf(" %s %.1f s", name.c_str(), t);
    phases += t;
  }
  std::printf(", rest %.1f s (integrator, time steps)\n", seconds_since(w0) - setup - phases);
  std::fflush(stdout);
  InitialConditions warm;
  warm.box = sim.hydro().box();
  warm.gas = sim.gas();
  return warm;
}

void timed_run(const ThroughputParams& p, const InitialConditions& warm, int threads) {
  omp_set_num_threads(threads);
  SphOptions o;
  o.kernel = p.kernel;
  const double heap0 = heap_bytes();
  sim::GasSystem sim({o}, warm);  // global steps from the warm state (one density/force pass)
  const double N = static_cast<double>(sim.gas().size());
  const int steps = p.steps > 0 ? p.steps : auto_steps(N);
  const auto before = sim.hydro().timers().phases();
  const double c0 = cpu_seconds();
  const auto w0 = Clock::now();
  std::uint64_t pairs = 0, dpairs = 0;
  for (int k = 0; k < steps; ++k) {
    sim.step(1e9);
    pairs += sim.hydro().force_interactions();
    dpairs += sim.hydro().density_interactions();
  }
  const double wall = seconds_since(w0);
  const double cpu = cpu_seconds() - c0;
  const double heap = (heap_bytes() - heap0) / N;
  const double ps = N * steps;
  std::printf(
      "sedov %d^3 (%zu particles, %s) threads %d, %d steps: %.3e particle-steps/s, "
      "%.3e pairs/s, %.1f neighbours, t = %.4f\n",
      p.n, sim.gas().size(), std::string(kernels::kernel_name(p.kernel)).c_str(), threads, steps,
      ps / wall, pairs / wall, pairs / ps, p.t_warm + sim.time());
  // On a shared machine wall time includes waiting for a core; CPU time does not. The
  // per-CPU-second rate x threads is what free cores would give with perfect scaling.
  std::printf(
      "    CPU %.2f s for %.2f s wall (%.2f cores busy): %.3e particle-steps per "
      "CPU-second, %.3e pairs per CPU-second\n",
      cpu, wall, cpu / wall, ps / cpu, pairs / cpu);
  std::printf("    density kernel sums per particle-step: %.2f (Newton-Raphson iterations)\n",
              dpairs / (pairs / ps) / ps);
  std::printf(
      "    memory: %.0f bytes/particle in GasState, %.0f bytes/particle of heap held by "
      "the simulation (state, tree, solver and integrator scratch)\n",
      state_bytes(sim.gas()), heap);
  const auto& after = sim.hydro().timers().phases();
  double phases = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    const double prev = i < before.size() ? before[i].second : 0.0;
    const double t = after[i].second - prev;
    phases += t;
    std::printf("    %-10s %7.3f s  (%4.1f %%)\n", after[i].first.c_str(), t, 100.0 * t / wall);
  }
  std::printf("    %-10s %7.3f s  (%4.1f %%)  integrator loops, EOS, time step\n", "rest",
              wall - phases, 100.0 * (wall - phases) / wall);
  std::fflush(stdout);
}

}  // namespace

void sedov_throughput(const ThroughputParams& p) {
  const int warm_threads = *std::max_element(p.threads.begin(), p.threads.end());
  const InitialConditions warm = warm_state(p, warm_threads);
  for (int t : p.threads) timed_run(p, warm, t);
}

}  // namespace orbita::sph::bench
