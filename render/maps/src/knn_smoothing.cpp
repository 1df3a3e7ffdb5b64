#include "orbita/maps/knn_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kd_tree.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::maps {

std::vector<double> knn_smoothing_lengths(const std::vector<double>& x,
                                          const std::vector<double>& y,
                                          const std::vector<double>& z, double support_radius,
                                          int k) {
  if (k < 1) throw InputError("render: neighbour number " + std::to_string(k) + " must be >= 1");
  if (!(support_radius > 0)) throw InputError("render: kernel support radius must be positive");
  if (y.size() != x.size() || z.size() != x.size())
    throw InputError("render: knn_smoothing_lengths: coordinate arrays differ in size");
  const std::size_t n = x.size();
  std::vector<double> h(n);
  if (n == 0) return h;
  if (n <= std::size_t(k)) {
    double lo[3] = {x[0], y[0], z[0]}, hi[3] = {x[0], y[0], z[0]};
    for (std::size_t i = 0; i < n; ++i) {
      const double p[3] = {x[i], y[i], z[i]};
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
    }
    const double ext =
        std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) + (n == 1 ? 1.0 : 0.0);
    std::fill(h.begin(), h.end(), ext / support_radius);
    return h;
  }
  const detail::KdTree tree(x.data(), y.data(), z.data(), n);
  // Tree order, in blocks of 256: each walk is bounded by the previous point's k-th distance
  // plus the distance between the two (triangle inequality), pruning from the first node on.
  const auto blocks = std::ptrdiff_t((n + 255) / 256);
#pragma omp parallel
  {
    std::vector<double> heap;
    heap.reserve(std::size_t(k));
#pragma omp for schedule(dynamic, 4)
    for (std::ptrdiff_t b = 0; b < blocks; ++b) {
      double prev = INFINITY;
      const double* prev_x = nullptr;
      for (std::size_t t = std::size_t(b) * 256; t < std::min(n, std::size_t(b + 1) * 256); ++t) {
        const double* p = tree.point(t);
        double bound2 = INFINITY;
        if (prev_x && std::isfinite(prev)) {
          const double r = std::hypot(p[0] - prev_x[0], p[1] - prev_x[1], p[2] - prev_x[2]);
          bound2 = (prev + r) * (prev + r) * (1 + 1e-12);
        }
        prev = std::sqrt(tree.kth_distance2(t, k, bound2, heap));
        prev_x = p;
        h[tree.index(t)] = prev / support_radius;
      }
    }
  }
  return h;
}

std::vector<double> knn_smoothing_lengths(const ParticleGroupView& g, double support_radius,
                                          int k) {
  const FieldView* c = g.find("Coordinates");
  if (!c || c->components != 3)
    throw InputError("render: " + g.kind + " particles have no 3-vector Coordinates");
  std::vector<double> x(g.count), y(g.count), z(g.count);
  for (std::size_t i = 0; i < g.count; ++i)
    x[i] = c->at(i, 0), y[i] = c->at(i, 1), z[i] = c->at(i, 2);
  return knn_smoothing_lengths(x, y, z, support_radius, k);
}

}  // namespace orbita::maps
