#include "setups/estimates.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "orbita/sph/tree.hpp"

namespace orbita::sim {

namespace {

double unit_ball(int dim) {
  return dim == 3 ? 4.0 / 3.0 * std::numbers::pi : dim == 2 ? std::numbers::pi : 2.0;
}

}  // namespace

std::vector<double> neighbour_smoothing_lengths(const sph::GasState& g, const sph::Box& box,
                                                int dim, double eta, double support) {
  const std::size_t n = g.size();
  std::vector<double> h(n, 0.0);
  if (n < 2) return std::vector<double>(n, 1.0);
  const std::size_t k = std::min<std::size_t>(
      n - 1, std::max<std::size_t>(2, std::lround(unit_ball(dim) * std::pow(support * eta, dim))));
  sph::NeighbourTree tree;
  tree.build(g.x.data(), g.y.data(), g.z.data(), n, box);
  // First radius: the spacing of n points spread over their bounding box, times k^(1/d).
  double volume = 1;
  const std::vector<double>* axes[3] = {&g.x, &g.y, &g.z};
  for (int a = 0; a < dim; ++a) {
    const auto [lo, hi] = std::minmax_element(axes[a]->begin(), axes[a]->end());
    volume *= std::max(*hi - *lo, 1e-300);
  }
  const double r0 = std::pow(volume * static_cast<double>(k) / static_cast<double>(n), 1.0 / dim);
#pragma omp parallel
  {
    sph::Candidates c;
    std::vector<double> d2;
    double r = r0;
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      for (;;) {
        c.clear();
        tree.gather_point(g.x[i], g.y[i], g.z[i], r, 0.0, c);
        d2.clear();
        for (std::size_t j = 0; j < c.size(); ++j) {
          const double dx = c.x[j] - g.x[i], dy = c.y[j] - g.y[i], dz = c.z[j] - g.z[i];
          const double s = dx * dx + dy * dy + dz * dz;
          if (s <= r * r) d2.push_back(s);
        }
        if (d2.size() > k) break;  // itself and k others
        r *= 2;
      }
      std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(k), d2.end());
      const double dk = std::sqrt(d2[k]);
      h[i] = dk / support;
      r = 1.5 * dk;  // the next particle (tree-near in file order, usually) starts from here
    }
  }
  return h;
}

double default_softening(const CollisionlessParticles& p) {
  const std::size_t n = p.size();
  if (n < 2) return 0.0;
  double M = 0, cx = 0, cy = 0, cz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    M += p.m[i];
    cx += p.m[i] * p.x[i], cy += p.m[i] * p.y[i], cz += p.m[i] * p.z[i];
  }
  cx /= M, cy /= M, cz /= M;
  std::vector<std::pair<double, double>> rm(n);  // (r, m)
  for (std::size_t i = 0; i < n; ++i)
    rm[i] = {std::hypot(p.x[i] - cx, p.y[i] - cy, p.z[i] - cz), p.m[i]};
  std::sort(rm.begin(), rm.end());
  double enclosed = 0;
  std::size_t inside = 0;
  while (inside < n && enclosed + rm[inside].second <= 0.5 * M) enclosed += rm[inside++].second;
  inside = std::max<std::size_t>(inside, 1);
  const double r_half = std::max(rm[inside - 1].first, rm[std::min(inside, n - 1)].first);
  const double spacing =
      std::cbrt(4.0 / 3.0 * std::numbers::pi * std::pow(r_half, 3) / static_cast<double>(inside));
  return 0.5 * spacing;
}

}  // namespace orbita::sim
