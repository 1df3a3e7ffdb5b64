// 3D grid: the SPH interpolant sampled at cell centres (same sums as the slice, in 3D).
#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/render/interpolate.hpp"
#include "orbita/sph/kernels.hpp"
#include "thread_images.hpp"

namespace orbita::render {
namespace {

// Index range of cell centres lo + (i + 1/2) d within [c - r, c + r].
std::pair<int, int> cell_range(double c, double r, double lo, double d, int n) {
  return {std::max(0, int(std::ceil((c - r - lo) / d - 0.5))),
          std::min(n - 1, int(std::floor((c + r - lo) / d - 0.5)))};
}

template <class K>
void grid_deposit(const SphSample& p, const Grid3D& g, bool shepard, detail::ThreadImages& images) {
  using W3 = sph::Kernel<K, 3>;
  const double d0 = g.spacing(0), d1 = g.spacing(1), d2 = g.spacing(2);
  const auto n = std::ptrdiff_t(p.u.size());
#pragma omp parallel
  {
    double* num = images.mine(0);
    double* den = shepard ? images.mine(1) : nullptr;
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t j = 0; j < n; ++j) {
      const double h = p.h[j], R = K::radius * h, R2 = R * R;
      const auto [i0, i1] = cell_range(p.u[j], R, g.lo[0], d0, g.n[0]);
      const auto [k0, k1] = cell_range(p.v[j], R, g.lo[1], d1, g.n[1]);
      const auto [l0, l1] = cell_range(p.w[j], R, g.lo[2], d2, g.n[2]);
      const double vol = p.density ? 0.0 : p.m[j] / p.rho[j];
      const double c = p.density ? p.m[j] : vol * p.a[j];
      for (int l = l0; l <= l1; ++l) {
        const double ez = g.lo[2] + (l + 0.5) * d2 - p.w[j];
        for (int k = k0; k <= k1; ++k) {
          const double ey = g.lo[1] + (k + 0.5) * d1 - p.v[j];
          const double r2yz = ey * ey + ez * ez;
          if (r2yz >= R2) continue;
          const std::size_t base = g.index(0, k, l);
          for (int i = i0; i <= i1; ++i) {
            const double ex = g.lo[0] + (i + 0.5) * d0 - p.u[j];
            const double r2 = ex * ex + r2yz;
            if (r2 >= R2) continue;
            const double w = W3::W(std::sqrt(r2), h);
            num[base + i] += c * w;
            if (den) den[base + i] += vol * w;
          }
        }
      }
    }
  }
}

}  // namespace

void grid_map(const SphSample& p, Grid3D& g, sph::KernelKind kernel, bool shepard) {
  for (int d = 0; d < 3; ++d)
    if (g.n[d] < 1 || !(g.hi[d] > g.lo[d])) throw InputError("render: empty 3D grid");
  if (shepard && p.rho.empty())
    throw InputError("render: Shepard normalisation needs the Density field");
  const std::size_t cells = std::size_t(g.n[0]) * g.n[1] * g.n[2];
  detail::ThreadImages images(cells, shepard ? 2 : 1);
  sph::with_kernel(kernel, [&](auto k) { grid_deposit<decltype(k)>(p, g, shepard, images); });
  images.merge(0, g.v);
  if (shepard) {
    std::vector<double> den;
    images.merge(1, den);
    for (std::size_t q = 0; q < cells; ++q) g.v[q] = den[q] > 0 ? g.v[q] / den[q] : 0.0;
  }
}

}  // namespace orbita::render
