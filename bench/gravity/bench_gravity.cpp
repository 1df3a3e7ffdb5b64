// Tree vs direct-summation gravity timings (own main; run: bench_gravity [--large] [--theta T]
// [--essential]; --essential prints the volumes of locally essential sets instead).
//
// Tree: build + walk, all particles, Plummer sphere (a = 1), cubic-kernel softening with
// h = 1.2 (m/rho)^(1/3). Direct: O(N^2) with the same pair terms, timed on min(N, 2000) targets
// against all N sources and scaled to per-particle cost (direct cost per target is exactly
// proportional to N). Reports time per particle, the tree/direct crossover N and the speed-up.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "essential_volume.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

using namespace orbita::gravity;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct TreeTime {
  double build, total;  // wall-clock seconds per call
  double cpu;           // process CPU seconds per call (all threads): insensitive to waiting
};

// Best of repeated runs (at least `reps`, and for at least 0.3 s): the machine is shared, the
// minimum is the least disturbed figure. Accelerations only (no potential), as an SPH step calls
// it.
TreeTime time_tree(const test::Gas& g, const TreeOptions& o, int reps) {
  TreeTime best{1e300, 1e300, 1e300};
  std::vector<double> ax(g.size()), ay(g.size()), az(g.size());
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < reps || seconds_since(start) < 0.3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const Tree tree(g.view(), o);
    const double tb = seconds_since(t0);
    tree.accelerations(g.view(), {ax.data(), ay.data(), az.data(), nullptr});
    best.build = std::min(best.build, tb);
    best.total = std::min(best.total, seconds_since(t0));
    best.cpu = std::min(best.cpu, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  return best;
}

// Direct summation seconds per target particle (all N targets if N <= 4000, else the first 2000
// against all N sources: the cost per target is exactly proportional to N). Returns wall-clock
// time; `cpu` receives the process CPU time per target.
double time_direct(const test::Gas& g, const TreeOptions& o, double& cpu) {
  const std::size_t nt = g.size() <= 4000 ? g.size() : 2000;
  GasView src = g.view(), tgt = src;
  tgt.n = nt;
  std::vector<double> ax(nt), ay(nt), az(nt);
  double best = 1e300, best_cpu = 1e300;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < 2 || seconds_since(start) < 0.3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    direct_accelerations(src, tgt, o, {ax.data(), ay.data(), az.data(), nullptr});
    best = std::min(best, seconds_since(t0));
    best_cpu = std::min(best_cpu, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  cpu = best_cpu / static_cast<double>(nt);
  return best / static_cast<double>(nt);
}

std::string load_average() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  char buf[64] = "?";
  if (f) {
    if (!std::fgets(buf, sizeof buf, f)) buf[0] = 0;
    std::fclose(f);
  }
  std::string s(buf);
  return s.substr(0, s.find(' '));
}

}  // namespace

int main(int argc, char** argv) {
  bool large = false, essential = false;
  TreeOptions o;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--large"))
      large = true;
    else if (!std::strcmp(argv[i], "--essential"))
      essential = true;
    else if (!std::strcmp(argv[i], "--theta") && i + 1 < argc)
      o.theta = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--large] [--theta T] [--essential]\n", argv[0]);
      return 2;
    }
  }
  if (essential) {
    print_essential_volumes(o.theta);
    return 0;
  }
  std::printf(
      "gravity bench: %d OpenMP threads, theta %.2f, kernel softening (cubic), quadrupole;"
      " 1-min load average %s (wall-clock figures scale with machine load)\n",
      omp_get_max_threads(), o.theta, load_average().c_str());

  std::printf("\ncrossover scan (us per particle, CPU time):\n%8s %10s %10s\n", "N", "tree",
              "direct");
  std::size_t crossover = 0;
  for (const std::size_t n : {64u, 128u, 256u, 512u, 1024u, 2048u, 4096u}) {
    const test::Gas g = test::plummer(n, 1.0, 1.0, 7);
    const double tt = time_tree(g, o, 5).cpu / static_cast<double>(n);
    double td = 0;
    time_direct(g, o, td);
    std::printf("%8zu %10.3f %10.3f\n", n, 1e6 * tt, 1e6 * td);
    if (tt >= td)
      crossover = 0;  // crossover = first N from which the tree wins at every larger N
    else if (crossover == 0)
      crossover = n;
  }
  if (crossover)
    std::printf("crossover: the tree is faster for every scanned N >= %zu\n", crossover);
  else
    std::printf("crossover: above the scanned range\n");

  std::printf(
      "\nwall-clock and CPU (all threads) microseconds per particle; speed-up from CPU time\n"
      "%8s %10s %10s %12s %10s %12s %12s %10s\n",
      "N", "build_us", "tree_us", "tree_cpu_us", "direct_us", "direct_cpu_us", "direct_all_s",
      "speedup");
  std::vector<std::size_t> sizes{10000, 100000};
  if (large) sizes.push_back(1000000);
  for (const std::size_t n : sizes) {
    const test::Gas g = test::plummer(n, 1.0, 1.0, 11);
    const TreeTime t = time_tree(g, o, 1);
    double td_cpu = 0;
    const double td = time_direct(g, o, td_cpu);
    const double per = t.total / static_cast<double>(n), per_cpu = t.cpu / static_cast<double>(n);
    std::printf("%8zu %10.3f %10.3f %12.3f %10.3f %12.3f %12.2f %10.1f\n", n,
                1e6 * t.build / static_cast<double>(n), 1e6 * per, 1e6 * per_cpu, 1e6 * td,
                1e6 * td_cpu, td * static_cast<double>(n), td_cpu / per_cpu);
  }

  // Evrard-collapse size: 10,659 particles, rho ~ 1/r in a unit sphere (r = R u^(1/2)).
  {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    test::Gas g;
    const std::size_t n = 10659;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = std::sqrt(u(rng));
      double ux, uy, uz;
      test::random_direction(rng, ux, uy, uz);
      const double rho = 1.0 / (2.0 * std::numbers::pi * std::max(r, 1e-3));
      g.push(r * ux, r * uy, r * uz, 1.0 / n, test::kEta * std::cbrt(1.0 / n / rho));
    }
    const TreeTime t = time_tree(g, o, 10);
    const WalkCounts c = Tree(g.view(), o).count_interactions();
    std::printf(
        "\nEvrard sphere N = %zu: tree gravity %.3f us per particle wall (%.3f us CPU, build "
        "%.3f us), %.2f ms per step\n",
        n, 1e6 * t.total / n, 1e6 * t.cpu / n, 1e6 * t.build / n, 1e3 * t.total);
    std::printf("  per particle: %.0f multipoles, %.0f far + %.0f near particle pairs\n", c.nodes,
                c.far, c.near);
  }
  return 0;
}
