// k-nearest-neighbour smoothing lengths of collisionless particles (knn_smoothing.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "orbita/core/errors.hpp"
#include "orbita/maps/knn_smoothing.hpp"

namespace orbita::maps {
namespace {

// Uniform random points in the unit cube, density n = N: for particles at least 0.2 from every
// face (their 32nd neighbour lies within ~0.07), E[(4/3) pi (R h)^3 n] = k (the k-th neighbour
// distance of a Poisson process). One particle's value scatters by 1/sqrt(k) = 18 %; the mean of
// ~4300 (correlated) ones is held to 2 %.
TEST(KnnSmoothing, UniformRandomDensityGivesKNeighboursInTheSupport) {
  const std::size_t n = 20000;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = u(rng), y[i] = u(rng), z[i] = u(rng);
  const double R = 2.0;
  for (int k : {16, 32, 64}) {
    const std::vector<double> h = knn_smoothing_lengths(x, y, z, R, k);
    double sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::min({x[i], y[i], z[i], 1 - x[i], 1 - y[i], 1 - z[i]}) < 0.2) continue;
      sum += 4.0 / 3 * std::numbers::pi * std::pow(R * h[i], 3) * double(n) / k;
      ++count;
    }
    EXPECT_GT(count, 4000);
    EXPECT_NEAR(sum / count, 1.0, 0.02) << "k = " << k;
    std::printf("k = %d: mean (4/3) pi (R h)^3 n / k = %.4f over %d particles\n", k, sum / count,
                count);
  }
}

// A cubic lattice of spacing a: the neighbour shells hold 6, 12, 8, 6 points at a, sqrt 2 a,
// sqrt 3 a, 2 a (26 within sqrt 3 a, 32 within 2 a), so away from the faces h = 2 a / R for
// k = 32 and sqrt 3 a / R for k = 26, exactly.
TEST(KnnSmoothing, LatticeIsExact) {
  const int side = 14;
  const double a = 1.0 / side;
  std::vector<double> x, y, z;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int l = 0; l < side; ++l) x.push_back(i * a), y.push_back(j * a), z.push_back(l * a);
  const double R = 2.0;
  const std::vector<double> h32 = knn_smoothing_lengths(x, y, z, R, 32);
  const std::vector<double> h26 = knn_smoothing_lengths(x, y, z, R, 26);
  int interior = 0;
  for (std::size_t q = 0; q < x.size(); ++q) {
    const double edge = std::min({x[q], y[q], z[q], 1 - a - x[q], 1 - a - y[q], 1 - a - z[q]});
    if (edge < 2.5 * a) continue;
    ++interior;
    EXPECT_NEAR(h32[q], 2 * a / R, 1e-12);
    EXPECT_NEAR(h26[q], std::sqrt(3.0) * a / R, 1e-12);
  }
  EXPECT_GT(interior, 500);
}

TEST(KnnSmoothing, SmallSetsAndBadArguments) {
  const std::vector<double> x{0, 1, 0}, y{0, 0, 1}, z{0, 0, 0};
  const std::vector<double> h = knn_smoothing_lengths(x, y, z, 2.0, 32);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_NEAR(h[0], std::sqrt(2.0) / 2, 1e-12);  // extent sqrt 2, support 2
  EXPECT_THROW(knn_smoothing_lengths(x, y, z, 2.0, 0), InputError);
  EXPECT_THROW(knn_smoothing_lengths(x, y, z, 0.0, 32), InputError);
  EXPECT_TRUE(knn_smoothing_lengths({}, {}, {}, 2.0).empty());
}

// Not part of the suite (run with --gtest_also_run_disabled_tests): 1e6 particles of a
// centrally concentrated cloud (r ~ u^2), the time printed.
TEST(KnnSmoothing, DISABLED_MillionParticlesTiming) {
  const std::size_t n = 1000000;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = u(rng) * u(rng), a = g(rng), b = g(rng), c = g(rng);
    const double s = r / std::sqrt(a * a + b * b + c * c);
    x[i] = a * s, y[i] = b * s, z[i] = c * s;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> h = knn_smoothing_lengths(x, y, z, 2.0, 32);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("knn_smoothing_lengths: %zu particles, k = 32: %.2f s\n", n, dt);
  EXPECT_EQ(h.size(), n);
}

}  // namespace
}  // namespace orbita::maps
