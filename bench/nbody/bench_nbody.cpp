// N-body timings (a timed driver, not a unit test): Wisdom-Holman on the outer solar system, and
// scaling with the number of planets and of test particles. Prints ns per step and per body-step.
//   bench_nbody [steps]     (default 1e6 steps for the outer solar system)
// Targets (issue 4): 0.45 s (output every 1000 steps) and 0.75 s (output every step) for 1e6
// steps. Peers are compared by whole runs timed in the same hour (docs/nbody.md, Performance).
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <numbers>

#include "orbita/core/config.hpp"
#include "orbita/nbody/elements.hpp"
#include "orbita/nbody/gravity.hpp"
#include "orbita/nbody/integrator.hpp"
#include "orbita/nbody/options.hpp"

using namespace orbita;
using namespace orbita::nbody;

namespace orbita::nbody {
void bench_hybrid(double& sink);  // bench_hybrid.cpp: the scattering scene
}

namespace {

// Process CPU time: on a shared machine wall time measures the neighbours too. (With several
// threads it is the sum over threads; the threaded runs below also print wall time.)
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

PointMasses outer_solar_system() {
  const auto scene =
      std::filesystem::path(__FILE__).parent_path() / "../../scenes/outer_solar_system.toml";
  Config c = Config::load(scene);
  return read_bodies(c.root(), parse_options(c.root().section("nbody")));
}

// Runs `steps` steps, synchronising every `every` steps; returns CPU seconds. `into`: the output
// row goes through synchronised_into (a reused buffer, as a driver writing rows would), else
// through synchronised() (a new PointMasses per row). A coordinate of each output is accumulated
// into `sink` so that nothing is optimised away.
double time_run(const Options& o, const PointMasses& b, long steps, long every, double& sink,
                bool into = true) {
  auto in = make_integrator(o);
  in->init(b, 0.0);
  PointMasses row;
  const double t0 = cpu_seconds();
  for (long s = 1; s <= steps; ++s) {
    in->step();
    if (s % every != 0) continue;
    if (into) {
      in->synchronised_into(row);
      sink += row.pos[1].x();
    } else {
      sink += in->synchronised().pos[1].x();
    }
  }
  return cpu_seconds() - t0;
}

// Minimum over `repeats` runs (the machine is shared: the minimum is the least disturbed).
double min_run(int repeats, const Options& o, const PointMasses& b, long steps, long every,
               double& sink, bool into = true) {
  double best = 1e300;
  for (int k = 0; k < repeats; ++k) best = std::min(best, time_run(o, b, steps, every, sink, into));
  return best;
}

// n planets of 1e-7 Msun on near-circular orbits from 1 AU outwards, spaced by 10 mutual Hill
// radii.
// "p7", "t12": built piecewise ("p" + std::to_string(i) trips gcc 12's -Wrestrict false positive).
std::string body_name(char prefix, int i) {
  std::string s(1, prefix);
  s += std::to_string(i);
  return s;
}

PointMasses planets(int n, int test_particles) {
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  double a = 1.0;
  for (int i = 0; i < n; ++i) {
    Elements el;
    el.a = a;
    el.e = 0.01;
    el.inc = 0.01 * i;
    el.f = 2.4 * i;
    const StateVector s = elements_to_cartesian(1.0, el);
    b.add(body_name('p', i), 1e-7, 0.0, s.r, s.v);
    a *= 1.0 + 10.0 * std::cbrt(2e-7 / 3.0);
  }
  for (int k = 0; k < test_particles; ++k) {
    Elements el;
    el.a = 1.5 + 3.0 * (k + 0.5) / test_particles;
    el.e = 0.05;
    el.inc = 0.02;
    el.f = 0.618 * k;
    const StateVector s = elements_to_cartesian(1.0, el);
    b.add(body_name('t', k), 0.0, 0.0, s.r, s.v);
  }
  return b;
}

// The outer solar system with every WH configuration: time per step with sparse and with
// per-step synchronised output.
void bench_outer_solar_system(long steps, double& sink) {
  const PointMasses oss = outer_solar_system();
  const double PJ = 2.0 * std::numbers::pi * std::pow(5.2026, 1.5);
  std::printf(
      "Outer solar system (Sun + 4 planets + Pluto as test particle), WH Jacobi, dt = P_J/20, %ld "
      "steps\n",
      steps);
  std::printf(
      "(CPU time, minimum of 3 runs; 'every step' scaled from 1/20 of the run with a\n"
      " corrector; 'by value' returns a new PointMasses per row)\n");
  std::printf("%-34s %11s %11s %11s %9s %15s\n", "configuration", "every 1000", "every step",
              "by value", "ns/step", "ns/planet-step");
  struct Config {
    Splitting sp;
    Kernel kernel;
    int corrector;
  };
  for (const Config& cf :
       {Config{Splitting::dkd, Kernel::standard, 0}, Config{Splitting::kdk, Kernel::standard, 0},
        Config{Splitting::dkd, Kernel::standard, 11}, Config{Splitting::kdk, Kernel::standard, 11},
        Config{Splitting::dkd, Kernel::modified_kick, 0},
        Config{Splitting::dkd, Kernel::modified_kick, 11}}) {
    Options o;
    o.dt = PJ / 20.0;
    o.corrector = cf.corrector;
    o.splitting = cf.sp;
    o.kernel = cf.kernel;
    const double t1000 = min_run(3, o, oss, steps, 1000, sink);
    const long st1 = cf.corrector ? steps / 20 : steps;
    const double scale = static_cast<double>(steps) / st1;
    const double t1 = min_run(3, o, oss, st1, 1, sink) * scale;
    const double tv = min_run(3, o, oss, st1, 1, sink, false) * scale;
    char label[64];
    std::snprintf(label, sizeof label, "%s, %s, corrector %d",
                  cf.sp == Splitting::dkd ? "dkd" : "kdk",
                  cf.kernel == Kernel::standard ? "standard" : "modified kick", cf.corrector);
    std::printf("%-34s %9.3f s %9.3f s %9.3f s %9.1f %15.1f\n", label, t1000, t1, tv,
                1e9 * t1000 / steps, 1e9 * t1000 / steps / 5.0);
    // t1 = steps (t_step + t_sync), t1000 ~ steps t_step: one output costs (t1 - t1000) / t1000
    // steps.
    std::printf("%-34s one synchronised output costs %.2f steps\n", "", (t1 - t1000) / t1000);
  }
  std::printf("targets: 0.45 s / 0.75 s (compare peers in the same hour: docs/nbody.md)\n\n");
}

void bench_planet_scaling(double& sink) {
  std::printf(
      "Scaling with the number of planets (WH Jacobi dkd, dt = P(1 AU)/30, output every 1000 "
      "steps)\n");
  std::printf("%8s %12s %16s\n", "planets", "ns/step", "ns/planet-step");
  for (int n : {2, 5, 10, 20, 50, 100}) {
    Options o;
    o.dt = 2.0 * std::numbers::pi / 30.0;
    const long st = std::max(2000L, 2000000L / (n * n));
    const double t = time_run(o, planets(n, 0), st, 1000, sink);
    std::printf("%8d %12.1f %16.1f\n", n, 1e9 * t / st, 1e9 * t / st / n);
  }
}

// Test particles are stepped in parallel: wall time of the steps alone (the set-up, serial, is
// left out) with one thread and with all.
void bench_test_particles(double& sink) {
  const int threads = omp_get_max_threads();
  std::printf(
      "\nScaling with test particles (5 planets, WH Jacobi dkd; wall time of the steps, 1 and %d "
      "OpenMP threads)\n",
      threads);
  std::printf("%10s %20s %20s %9s\n", "particles", "ns/particle-step (1)", "ns/particle-step (N)",
              "speed-up");
  for (int np : {100, 1000, 10000, 100000, 1000000}) {
    Options o;
    o.dt = 2.0 * std::numbers::pi / 30.0;
    const long st = std::max(20L, 10000000L / np);
    const PointMasses b = planets(5, np);
    double per[2];
    for (int k = 0; k < 2; ++k) {
      omp_set_num_threads(k == 0 ? 1 : threads);
      auto in = make_integrator(o);
      in->init(b, 0.0);
      const auto w0 = std::chrono::steady_clock::now();
      for (long s = 0; s < st; ++s) in->step();
      per[k] = 1e9 * std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() /
               static_cast<double>(st) / np;
      sink += in->synchronised().pos[1].x();
    }
    std::printf("%10d %20.1f %20.1f %8.2fx\n", np, per[0], per[1], per[0] / per[1]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // bench_nbody [steps = 1e6]
  const long steps = argc > 1 ? std::atol(argv[1]) : 1000000;
  if (steps < 1) {
    std::fprintf(stderr, "usage: bench_nbody [steps >= 1, default 1000000] (got '%s')\n", argv[1]);
    return 2;
  }
  double sink = 0.0;
  bench_outer_solar_system(steps, sink);
  bench_planet_scaling(sink);
  bench_test_particles(sink);
  orbita::nbody::bench_hybrid(sink);
  std::printf("(checksum %g)\n", sink);
  return 0;
}
