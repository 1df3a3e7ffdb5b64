// Timed driver for the SPH interpolators (own main, prints a table): column projection and slice
// of 1e5 and 1e6 particles onto 512^2 and 1024^2 pixels, and a 128^3 grid, on 1 and 2 threads.
// Targets (docs/render.md): 1e6 -> 1024^2 column <= 1 s on 2 threads; 128^3 grid <= 3 s.
//
// Particles: a Plummer sphere (scale a = 1, mass 1) with h = 1.2 (m / rho(r))^(1/3) from the
// analytic density rho = 3 / (4 pi) (1 + r^2)^(-5/2), so h spans ~0.01 .. 1 as in real runs.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>

#include "orbita/maps/column.hpp"
#include "orbita/maps/grid_map.hpp"
#include "orbita/maps/slice.hpp"

using namespace orbita;
using namespace orbita::maps;

namespace {

SphSample plummer(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  SphSample p;
  const double m = 1.0 / double(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Inverse of the enclosed mass M(r) = r^3 / (1 + r^2)^(3/2), truncated at 99 %.
    const double X = 0.99 * U(rng) + 1e-12;
    const double r = 1.0 / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0);
    const double cz = 2 * U(rng) - 1, phi = 2 * M_PI * U(rng), sz = std::sqrt(1 - cz * cz);
    p.u.push_back(r * sz * std::cos(phi));
    p.v.push_back(r * sz * std::sin(phi));
    p.w.push_back(r * cz);
    const double rho = 3.0 / (4 * M_PI) * std::pow(1 + r * r, -2.5);
    p.m.push_back(m);
    p.rho.push_back(rho);
    p.h.push_back(1.2 * std::cbrt(m / rho));
  }
  return p;
}

// Pixel-particle pairs a column projection visits: the clipped support boxes (work scales with it).
double overlaps(const SphSample& p, const PlaneSpec& s) {
  const double dx = (s.x1 - s.x0) / s.nx;
  double sum = 0;
  for (std::size_t j = 0; j < p.u.size(); ++j) {
    const double R = 2 * p.h[j];
    auto span = [&](double c, double lo, int n) {
      const double a = std::max(0.0, std::floor((c - R - lo) / dx));
      const double b = std::min(double(n), std::floor((c + R - lo) / dx) + 1);
      return std::max(0.0, b - a);
    };
    sum += span(p.u[j], s.x0, s.nx) * span(p.v[j], s.y0, s.ny);
  }
  return sum;
}

// Wall and process CPU seconds (all threads) of f(), the minimum of `repeats` runs of each: the
// machine is shared, so the least disturbed run is the one to compare with the targets.
struct Times {
  double wall, cpu;
};
template <class F>
Times seconds(F&& f, int repeats = 3) {
  Times best{1e300, 1e300};
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    best.wall = std::min(
        best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    best.cpu = std::min(best.cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  return best;
}

// Mass the image must hold: sum_j m_j x (exact kernel fraction in the image rectangle), from the
// edge decomposition of ProjectedKernel::G (projected_kernel.hpp), independent of the deposit.
double mass_in_image(const SphSample& p, const PlaneSpec& s, const ProjectedKernel& k) {
  double sum = 0;
  for (std::size_t j = 0; j < p.u.size(); ++j) {
    const double hi = 1 / p.h[j];
    const double X0 = (s.x0 - p.u[j]) * hi, X1 = (s.x1 - p.u[j]) * hi;
    const double Y0 = (s.y0 - p.v[j]) * hi, Y1 = (s.y1 - p.v[j]) * hi;
    auto e = [&](double d, double t0, double t1) {
      return std::copysign(1.0, d) * (k.G(std::abs(d), t1) - k.G(std::abs(d), t0));
    };
    sum += p.m[j] * (e(Y1, X0, X1) - e(Y0, X0, X1) + e(X1, Y0, Y1) - e(X0, Y0, Y1));
  }
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  // `bench_render quick` runs only the small cases; `bench_render N RES` one column/slice case;
  // `bench_render grid N` only the 128^3 grid of N particles.
  const bool quick = argc > 1 && std::string(argv[1]) == "quick";
  const bool grid_only = argc > 2 && std::string(argv[1]) == "grid";
  const bool one = argc > 2 && !grid_only;
  const std::size_t n_one = one ? std::size_t(std::atof(argv[1])) : 0;
  const int res_one = one ? std::atoi(argv[2]) : 0;
  const ProjectedKernel kernel(kernels::KernelKind::cubic);
  std::printf(
      "# targets: 1e6 -> 1024^2 column <= 1 s on 2 threads, 128^3 grid <= 3 s, with exact\n"
      "# sub-pixel mass; SPLASH 3.6.0 on this machine kind: 5.8 s (column, 1 thread) and\n"
      "# 22.5 s (grid, 2 threads). Times: minimum of 3 runs (wall) and of their CPU time.\n");
  std::printf("%-8s %-9s %-8s %7s %10s %10s %12s %12s\n", "what", "particles", "pixels", "threads",
              "wall [s]", "cpu [s]", "check", "cpu ns/pair");
  for (std::size_t n : {std::size_t(100000), std::size_t(1000000)}) {
    if (quick && n > 100000) break;
    if (one) n = n_one;
    if (grid_only) n = std::size_t(std::atof(argv[2]));
    const SphSample p = plummer(n);
    for (int res : {512, 1024}) {
      if (grid_only) break;
      if (one) res = res_one;
      PlaneSpec s;
      s.nx = s.ny = res;
      s.x0 = s.y0 = -3, s.x1 = s.y1 = 3;
      const double pairs = overlaps(p, s), mass = mass_in_image(p, s, kernel);
      std::printf("# %zu -> %d^2: %.3g direct pixel-particle pairs, mass in image %.9f\n", n, res,
                  pairs, mass);
      for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Map2D m;
        const Times tc = seconds([&] { m = column_map(p, s, kernel); });
        // check: relative mass error of the image against mass_in_image; CPU ns per direct pair
        // (the work of the direct method, so the pyramid's gain shows).
        std::printf("%-8s %-9zu %4d^2   %7d %10.3f %10.3f %12.2e %12.3f\n", "column", n, res,
                    threads, tc.wall, tc.cpu, m.integral() / mass - 1, 1e9 * tc.cpu / pairs);
        const Times ts = seconds([&] { m = slice_map(p, s, kernels::KernelKind::cubic, false); });
        std::printf("%-8s %-9zu %4d^2   %7d %10.3f %10.3f %12.6f\n", "slice", n, res, threads,
                    ts.wall, ts.cpu, m.at(res / 2, res / 2));  // ~ rho(0) = 3/(4 pi) = 0.2387
      }
      if (one) return EXIT_SUCCESS;
    }
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      Grid3D g;
      g.n = {128, 128, 128};
      g.lo = {-3, -3, -3};
      g.hi = {3, 3, 3};
      const Times tg = seconds([&] { grid_map(p, g, kernels::KernelKind::cubic, false); });
      std::printf("%-8s %-9zu %5s    %7d %10.3f %10.3f %12.6f\n", "grid", n, "128^3", threads,
                  tg.wall, tg.cpu, g.v[g.index(64, 64, 64)]);
    }
    if (grid_only) break;
  }
  return EXIT_SUCCESS;
}
