// 3D grid: the SPH interpolant sampled at cell centres (same sums as the slice, in 3D).
//   A(r_c) = sum_j c_j W(|r_c - r_j|, h_j),  c_j = m_j (Density) or m_j A_j / rho_j,
// W = sigma_3 / h^3 f(q) the run's kernel (Monaghan 1992, ARA&A 30, 543).
//
// Speed: particles are visited in the order of the 16^3-cell block holding their centre, so a
// thread's writes stay in a few cached blocks; for each (k, l) row of cells only the chord of the
// support sphere is visited (no per-cell support test), in a loop the compiler vectorises.
#include "orbita/maps/grid_map.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "thread_images.hpp"

namespace orbita::maps {
namespace {

// Index range [first, last] of cell centres lo + (i + 1/2) d within [c - r, c + r], clipped.
std::pair<int, int> cell_range(double c, double r, double lo, double d, int n) {
  return {std::max(0, int(std::ceil((c - r - lo) / d - 0.5))),
          std::min(n - 1, int(std::floor((c + r - lo) / d - 0.5)))};
}

// Particle indices ordered by the 16^3-cell block of their centre (counting sort; centres off the
// grid go to the nearest border block). Only the order of the additions changes (rounding).
std::vector<std::size_t> block_order(const SphSample& p, const Grid3D& g) {
  constexpr int kBlock = 16;
  std::array<int, 3> nb{};
  std::array<double, 3> f{};
  for (int d = 0; d < 3; ++d) {
    nb[d] = (g.n[d] + kBlock - 1) / kBlock;
    f[d] = 1.0 / (g.spacing(d) * kBlock);
  }
  const std::size_t n = p.u.size();
  const std::size_t blocks = std::size_t(nb[0]) * std::size_t(nb[1]) * std::size_t(nb[2]);
  std::vector<std::size_t> key(n), start(blocks + 1, 0), order(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double x[3] = {p.u[j], p.v[j], p.w[j]};
    std::size_t b[3];
    for (int d = 0; d < 3; ++d)
      b[d] = std::size_t(std::clamp((x[d] - g.lo[d]) * f[d], 0.0, nb[d] - 1.0));
    key[j] = (b[2] * nb[1] + b[1]) * nb[0] + b[0];
    ++start[key[j] + 1];
  }
  for (std::size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
  for (std::size_t j = 0; j < n; ++j) order[start[key[j]]++] = j;
  return order;
}

template <class K>
void grid_deposit(const SphSample& p, const Grid3D& g, bool shepard, detail::ThreadImages& images) {
  const double d0 = g.spacing(0), d1 = g.spacing(1), d2 = g.spacing(2);
  const std::vector<std::size_t> order = block_order(p, g);
  const auto n = std::ptrdiff_t(p.u.size());
#pragma omp parallel
  {
    double* num = images.mine(0);
    double* den = shepard ? images.mine(1) : nullptr;
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t jj = 0; jj < n; ++jj) {
      const std::size_t j = order[jj];
      const double h = p.h[j], R = K::radius * h, R2 = R * R, hinv = 1.0 / h;
      const double norm = K::sigma[2] * hinv * hinv * hinv;
      const auto [k0, k1] = cell_range(p.v[j], R, g.lo[1], d1, g.n[1]);
      const auto [l0, l1] = cell_range(p.w[j], R, g.lo[2], d2, g.n[2]);
      const double vol = p.density ? 0.0 : p.m[j] / p.rho[j];
      const double c = (p.density ? p.m[j] : vol * p.a[j]) * norm;
      const double cv = vol * norm;
      for (int l = l0; l <= l1; ++l) {
        const double ez = g.lo[2] + (l + 0.5) * d2 - p.w[j];
        for (int k = k0; k <= k1; ++k) {
          const double ey = g.lo[1] + (k + 0.5) * d1 - p.v[j];
          const double r2yz = ey * ey + ez * ez;
          if (r2yz >= R2) continue;
          // The row's chord of the support: |ex| < sqrt(R^2 - ey^2 - ez^2).
          const auto [i0, i1] = cell_range(p.u[j], std::sqrt(R2 - r2yz), g.lo[0], d0, g.n[0]);
          double* row = num + g.index(0, k, l);
          const double x0 = g.lo[0] + 0.5 * d0 - p.u[j];
#pragma omp simd
          for (int i = i0; i <= i1; ++i) {
            const double ex = x0 + i * d0;
            // min(): a centre on the chord's end by rounding gets f(R) = 0, never beyond.
            const double q = std::min(std::sqrt(ex * ex + r2yz) * hinv, double(K::radius));
            row[i] += c * K::f(q);
          }
          if (den) {
            double* drow = den + g.index(0, k, l);
            for (int i = i0; i <= i1; ++i) {
              const double ex = x0 + i * d0;
              const double q = std::min(std::sqrt(ex * ex + r2yz) * hinv, double(K::radius));
              drow[i] += cv * K::f(q);
            }
          }
        }
      }
    }
  }
}

}  // namespace

void grid_map(const SphSample& p, Grid3D& g, kernels::KernelKind kernel, bool shepard) {
  for (int d = 0; d < 3; ++d)
    if (g.n[d] < 1 || !(g.hi[d] > g.lo[d])) throw InputError("render: empty 3D grid");
  if (shepard && p.rho.empty())
    throw InputError("render: Shepard normalisation needs the Density field");
  const std::size_t cells = std::size_t(g.n[0]) * g.n[1] * g.n[2];
  detail::ThreadImages images(cells, shepard ? 2 : 1);
  kernels::with_kernel(kernel, [&](auto k) { grid_deposit<decltype(k)>(p, g, shepard, images); });
  images.merge(0, g.v);
  if (shepard) {
    std::vector<double> den;
    images.merge(1, den);
    for (std::size_t q = 0; q < cells; ++q) g.v[q] = den[q] > 0 ? g.v[q] / den[q] : 0.0;
  }
}

}  // namespace orbita::maps
