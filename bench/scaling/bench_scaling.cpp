// Cost per SPH particle-step against N: the Sedov blast (cubic kernel, global steps, gravity off)
// on n^3 lattices, n from the command line (default 22 32 64 128; 256 gives 1.68e7 particles in
// about 5.5 GiB), `steps` steady steps each after the set-up's first density and force pass.
// Prints, per size, the rate and where the time goes (ns per particle-step per phase), and draws
// them against log10 N into a PNG (--png PATH; docs/images/sedov_cost_per_particle_step.png is
// made with it). The set-up is timed in two parts: the initial conditions (the lattice, or the
// glass: --lattice glass, relaxed as one periodic tile of 32^3 and copied) and the first pass.
//   bench_scaling [--steps K] [--png PATH] [--lattice cubic|close_packed|glass] [n ...]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "orbita/render/frames.hpp"
#include "orbita/render/image.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using orbita::render::PlotSpec;
using orbita::render::Series;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Row {
  double n_particles = 0, ics_s = 0, first_s = 0,
         rate = 0;                   // particle-steps per second of wall time
  std::map<std::string, double> ns;  // per particle-step, by phase (and "rest")
};

Row measure(int n, int steps, orbita::sph::LatticeType lattice) {
  orbita::sph::SphOptions o;
  o.kernel = orbita::kernels::KernelKind::cubic;
  orbita::sph::SedovParams sp;
  sp.n_particles = static_cast<double>(n) * n * n;
  sp.lattice = lattice;
  Row row;
  const auto w0 = Clock::now();
  orbita::sph::InitialConditions ic = orbita::sph::sedov_setup(sp, o);
  row.ics_s = seconds_since(w0);
  const auto w1 = Clock::now();
  orbita::sim::GasSystem sim({o}, std::move(ic));
  row.first_s = seconds_since(w1);
  row.n_particles = static_cast<double>(sim.gas().size());
  const auto before = sim.timers().phases();
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) sim.step(1e30);
  const double wall = seconds_since(t0);
  const double ps = row.n_particles * steps;
  row.rate = ps / wall;
  double phases = 0;
  const auto& after = sim.timers().phases();
  for (std::size_t i = 0; i < after.size(); ++i) {
    const double t = after[i].second - (i < before.size() ? before[i].second : 0.0);
    row.ns[after[i].first] = 1e9 * t / ps;
    phases += t;
  }
  row.ns["rest"] = 1e9 * (wall - phases) / ps;
  return row;
}

void print(int n, const Row& r, int steps) {
  std::printf(
      "%4d^3 %10.0f particles  set-up %.2f s + first pass %.2f s  %d steps  %.3e "
      "particle-steps/s  %7.0f ns",
      n, r.n_particles, r.ics_s, r.first_s, steps, r.rate, 1e9 / r.rate);
  for (const auto& [name, ns] : r.ns) std::printf("  %s %.0f", name.c_str(), ns);
  std::printf("\n");
  std::fflush(stdout);
}

void plot(const std::filesystem::path& png, const std::vector<Row>& rows, int threads) {
  PlotSpec spec;
  spec.title = "Sedov, cubic kernel, global steps: cost per particle-step (" +
               std::to_string(threads) + " threads)";
  spec.x_label = "log10 N";
  spec.y_label = "ns per particle-step (wall time)";
  spec.show_legend = true;
  // The named phases of the plot; the integrator's small ones (drift, kick, predict) and the
  // untimed rest are summed as "other".
  const std::vector<std::string> named = {"density", "forces", "tree"};
  Series total{"total", {}, {}, 7};
  std::vector<Series> phase;
  for (std::size_t k = 0; k <= named.size(); ++k)
    phase.push_back({k < named.size() ? named[k] : "other", {}, {}, static_cast<int>(k)});
  for (const Row& r : rows) {
    const double x = std::log10(r.n_particles);
    total.x.push_back(x);
    total.y.push_back(1e9 / r.rate);
    for (Series& s : phase) {
      s.x.push_back(x);
      s.y.push_back(0.0);
    }
    for (const auto& [name, ns] : r.ns) {
      const auto it = std::find(named.begin(), named.end(), name);
      phase[static_cast<std::size_t>(it - named.begin())].y.back() += ns;
    }
  }
  spec.series.push_back(total);
  for (const Series& s : phase) spec.series.push_back(s);
  double top = 0;
  for (double y : total.y) top = std::max(top, y);
  spec.y_range = std::make_pair(0.0, 1.15 * top);
  orbita::render::FrameRenderer charts(1000, 620);
  orbita::render::write_png(png, charts.plot(spec));
  std::printf("wrote %s\n", png.string().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 5;
  std::filesystem::path png;
  std::vector<int> sizes;
  auto lattice = orbita::sph::LatticeType::cubic;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--steps" || a == "--png" || a == "--lattice") && i + 1 >= argc) {
      std::fprintf(stderr, "bench_scaling: %s needs a value\n", a.c_str());
      return 2;
    }
    if (a == "--steps") {
      steps = std::atoi(argv[++i]);
    } else if (a == "--png") {
      png = argv[++i];
    } else if (a == "--lattice") {
      const std::string v = argv[++i];
      if (v == "cubic") {
        lattice = orbita::sph::LatticeType::cubic;
      } else if (v == "close_packed") {
        lattice = orbita::sph::LatticeType::close_packed;
      } else if (v == "glass") {
        lattice = orbita::sph::LatticeType::glass;
      } else {
        std::fprintf(stderr, "bench_scaling: --lattice %s: not cubic, close_packed or glass\n",
                     v.c_str());
        return 2;
      }
    } else {
      const int n = std::atoi(a.c_str());
      if (n < 8 || n > 512) {
        std::fprintf(stderr, "bench_scaling: lattice side %s not in [8, 512]\n", a.c_str());
        return 2;
      }
      sizes.push_back(n);
    }
  }
  if (steps < 1) {
    std::fprintf(stderr, "bench_scaling: --steps must be at least 1\n");
    return 2;
  }
  if (sizes.empty()) sizes = {22, 32, 64, 128};
  const int threads = omp_get_max_threads();
  std::printf("Sedov (cubic kernel, global steps, gravity off), %d threads, %d steady steps each\n",
              threads, steps);
  std::vector<Row> rows;
  for (int n : sizes) {
    rows.push_back(measure(n, steps, lattice));
    print(n, rows.back(), steps);
  }
  const double base = rows.front().rate;
  for (std::size_t k = 0; k < rows.size(); ++k)
    std::printf("  N = %.3g: rate %.2f x that at N = %.3g\n", rows[k].n_particles,
                rows[k].rate / base, rows.front().n_particles);
  if (!png.empty()) plot(png, rows, threads);
  return 0;
}
