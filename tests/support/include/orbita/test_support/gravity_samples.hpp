#pragma once
// Particle samples for the gravity tests and bench_gravity: Plummer and uniform spheres with
// smoothing lengths from the analytic density, h = eta (m / rho)^(1/3) with eta = 1.2 (about 58
// neighbours for the cubic spline), so kernel softening matters at the scale of the inter-particle
// spacing.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "orbita/gravity/view.hpp"

namespace orbita::gravity::test {

struct Gas {
  std::vector<double> x, y, z, m, h, zeta;
  GasView view() const { return GasView::of(x, y, z, m, h); }
  std::size_t size() const { return x.size(); }
  void push(double px, double py, double pz, double pm, double ph) {
    x.push_back(px), y.push_back(py), z.push_back(pz), m.push_back(pm), h.push_back(ph);
  }
};

inline constexpr double kEta = 1.2;

inline void random_direction(std::mt19937_64& rng, double& ux, double& uy, double& uz) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double cz = u(rng), ph = std::numbers::pi * u(rng), s = std::sqrt(1 - cz * cz);
  ux = s * std::cos(ph), uy = s * std::sin(ph), uz = cz;
}

// Plummer sphere of total mass M and scale a (Aarseth, Henon & Wielen 1974 radii), truncated at
// 10 a (radius quantile < 0.99). rho = 3 M / (4 pi a^3) (1 + r^2/a^2)^(-5/2).
inline Gas plummer(std::size_t n, double M, double a, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Gas g;
  const double m = M / static_cast<double>(n);
  while (g.size() < n) {
    const double X = u(rng);
    if (X <= 0.0 || X > 0.99) continue;
    const double r = a / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0);
    double ux, uy, uz;
    random_direction(rng, ux, uy, uz);
    const double rho =
        3 * M / (4 * std::numbers::pi * a * a * a) * std::pow(1 + r * r / (a * a), -2.5);
    g.push(r * ux, r * uy, r * uz, m, kEta * std::cbrt(m / rho));
  }
  return g;
}

// Uniform sphere of mass M, radius R, random positions.
inline Gas uniform_sphere(std::size_t n, double M, double R, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-R, R);
  Gas g;
  const double m = M / static_cast<double>(n);
  const double rho = 3 * M / (4 * std::numbers::pi * R * R * R);
  while (g.size() < n) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z < R * R) g.push(x, y, z, m, kEta * std::cbrt(m / rho));
  }
  return g;
}

// Cubic lattice of spacing `dx` cut to a sphere of radius R, total mass M: a low-noise uniform
// sphere (no Poisson fluctuations of the potential).
inline Gas lattice_sphere(double dx, double M, double R) {
  Gas g;
  const int k = static_cast<int>(R / dx) + 1;
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j)
      for (int l = -k; l <= k; ++l) {
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, z = (l + 0.5) * dx;
        if (x * x + y * y + z * z < R * R) g.push(x, y, z, 0.0, kEta * dx);
      }
  for (auto& mi : g.m) mi = M / static_cast<double>(g.size());
  return g;
}

// Relative error |a - b| / |b| per particle.
inline std::vector<double> relative_errors(
    const std::vector<double>& ax, const std::vector<double>& ay, const std::vector<double>& az,
    const std::vector<double>& bx, const std::vector<double>& by, const std::vector<double>& bz) {
  std::vector<double> e(ax.size());
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double dx = ax[i] - bx[i], dy = ay[i] - by[i], dz = az[i] - bz[i];
    e[i] =
        std::sqrt((dx * dx + dy * dy + dz * dz) / (bx[i] * bx[i] + by[i] * by[i] + bz[i] * bz[i]));
  }
  return e;
}

// q-quantile (0..1) of a copy of v.
inline double quantile(std::vector<double> v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace orbita::gravity::test
