// Tree gravity on collisionless particles (issue 15): a Hernquist sphere (M = a = 1) of N dark
// matter particles, softening eps = 0.01 a (N/1e5)^(-1/3); for N from 1e4 to 4e6 the wall time of
// one tree evaluation on the threads given (OMP_NUM_THREADS), particle forces per second, and the
// relative force error against direct summation on 2,000 random targets (median and 99th
// percentile) at the default opening angle.
//   bench_galaxy [N_max = 1e6] [theta = default]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include "orbita/gravity/gravity.hpp"

namespace {

struct Sample {
  std::vector<double> x, y, z, m, eps;
};

// Positions from the Hernquist mass profile M(r)/M = r^2/(r + a)^2, truncated at 100 a.
Sample hernquist_positions(std::size_t n, std::uint64_t seed) {
  Sample s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double fmax = 100.0 * 100.0 / (101.0 * 101.0);
  const double eps = 0.01 * std::cbrt(1e5 / static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double q = std::sqrt(u(rng) * fmax), r = q / (1 - q);
    const double ct = 2 * u(rng) - 1, st = std::sqrt(1 - ct * ct),
                 ph = 2 * std::numbers::pi * u(rng);
    s.x.push_back(r * st * std::cos(ph));
    s.y.push_back(r * st * std::sin(ph));
    s.z.push_back(r * ct);
    s.m.push_back(1.0 / static_cast<double>(n));
    s.eps.push_back(eps);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace orbita;
  const double n_max = argc > 1 ? std::atof(argv[1]) : 1e6;
  gravity::TreeOptions opt;
  if (argc > 2) opt.theta = std::atof(argv[2]);
  fmt::print("# Hernquist sphere, tree gravity, theta = {}, leaf {}, group {}\n", opt.theta,
             opt.leaf_size, opt.group_size);
  fmt::print("{:>9} {:>9} {:>12} {:>14} {:>12} {:>12}\n", "N", "wall_s", "forces/s", "ns/particle",
             "median_err", "p99_err");
  for (double n = 1e4; n <= n_max * 1.0001; n *= (n < 1e6 ? std::sqrt(10.0) : 2.0)) {
    const auto N = static_cast<std::size_t>(std::llround(n));
    const Sample s = hernquist_positions(N, 42);
    const auto view = gravity::GasView::of(s.x, s.y, s.z, s.m, s.eps);
    std::vector<double> ax, ay, az;
    gravity::tree_accelerations(view, opt, ax, ay, az);  // warm-up (allocation, pages)
    const auto t0 = std::chrono::steady_clock::now();
    gravity::tree_accelerations(view, opt, ax, ay, az);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Reference: direct summation on a random subset of targets.
    const std::size_t k = std::min<std::size_t>(N, 2000);
    std::vector<double> tx, ty, tz, tm, te;
    std::vector<std::size_t> pick(N);
    for (std::size_t i = 0; i < N; ++i) pick[i] = i;
    std::mt19937_64 rng(7);
    std::shuffle(pick.begin(), pick.end(), rng);
    pick.resize(k);
    for (std::size_t i : pick)
      tx.push_back(s.x[i]), ty.push_back(s.y[i]), tz.push_back(s.z[i]), tm.push_back(s.m[i]),
          te.push_back(s.eps[i]);
    const auto targets = gravity::GasView::of(tx, ty, tz, tm, te);
    std::vector<double> dx, dy, dz;
    gravity::direct_accelerations(view, targets, opt, gravity::GasOutput::of(k, dx, dy, dz));
    std::vector<double> err(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = pick[j];
      const double e = std::hypot(ax[i] - dx[j], ay[i] - dy[j], az[i] - dz[j]);
      err[j] = e / std::hypot(dx[j], dy[j], dz[j]);
    }
    std::sort(err.begin(), err.end());
    fmt::print("{:>9} {:>9.3f} {:>12.4g} {:>14.1f} {:>12.3e} {:>12.3e}\n", N, wall,
               static_cast<double>(N) / wall, 1e9 * wall / static_cast<double>(N), err[k / 2],
               err[std::min(k - 1, k * 99 / 100)]);
    std::fflush(stdout);
  }
}
