// Cross-section slice: the SPH interpolant sampled at pixel centres on the plane w = w0.
#include "orbita/maps/slice.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "thread_images.hpp"
#include "tile_order.hpp"

namespace orbita::maps {
namespace {

// Layers: 0 = sum_j c_j W (c_j = m_j for Density, m_j A_j / rho_j otherwise),
//         1 = sum_j (m_j / rho_j) W (Shepard denominator; only when asked).
template <class K>
void slice_deposit(const SphSample& p, const PlaneSpec& s, bool shepard,
                   detail::ThreadImages& images) {
  using W3 = kernels::Kernel<K, 3>;
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny;
  const auto n = std::ptrdiff_t(p.u.size());
  const std::vector<std::size_t> order = detail::tile_order(p, s);
#pragma omp parallel
  {
    double* num = images.mine(0);
    double* den = shepard ? images.mine(1) : nullptr;
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t jj = 0; jj < n; ++jj) {
      const std::size_t j = order[jj];
      const double h = p.h[j], R = K::radius * h, dz = s.w0 - p.w[j];
      if (std::abs(dz) >= R) continue;
      const double Rxy = std::sqrt(R * R - dz * dz);
      const int i0 = std::max(0, int(std::ceil((p.u[j] - Rxy - s.x0) / dx - 0.5)));
      const int i1 = std::min(s.nx - 1, int(std::floor((p.u[j] + Rxy - s.x0) / dx - 0.5)));
      const int k0 = std::max(0, int(std::ceil((p.v[j] - Rxy - s.y0) / dy - 0.5)));
      const int k1 = std::min(s.ny - 1, int(std::floor((p.v[j] + Rxy - s.y0) / dy - 0.5)));
      const double vol = p.density ? 0.0 : p.m[j] / p.rho[j];
      const double c = p.density ? p.m[j] : vol * p.a[j];
      for (int k = k0; k <= k1; ++k) {
        const double ey = s.y0 + (k + 0.5) * dy - p.v[j];
        for (int i = i0; i <= i1; ++i) {
          const double ex = s.x0 + (i + 0.5) * dx - p.u[j];
          const double r2 = ex * ex + ey * ey + dz * dz;
          if (r2 >= R * R) continue;  // corners of the box: no square root
          const double w = W3::W(std::sqrt(r2), h);
          num[std::size_t(k) * s.nx + i] += c * w;
          if (den) den[std::size_t(k) * s.nx + i] += vol * w;
        }
      }
    }
  }
}

}  // namespace

Map2D slice_map(const SphSample& p, const PlaneSpec& s, kernels::KernelKind kernel, bool shepard) {
  if (s.nx < 1 || s.ny < 1 || !(s.x1 > s.x0) || !(s.y1 > s.y0))
    throw InputError("render: empty image plane");
  if (shepard && p.rho.empty())
    throw InputError("render: Shepard normalisation needs the Density field");
  detail::ThreadImages images(std::size_t(s.nx) * s.ny, shepard ? 2 : 1);
  kernels::with_kernel(kernel, [&](auto k) { slice_deposit<decltype(k)>(p, s, shepard, images); });
  Map2D out{s.nx, s.ny, s.x0, s.x1, s.y0, s.y1, {}};
  images.merge(0, out.v);
  if (shepard) {
    std::vector<double> den;
    images.merge(1, den);
    for (std::size_t q = 0; q < den.size(); ++q) out.v[q] = den[q] > 0 ? out.v[q] / den[q] : 0.0;
  }
  return out;
}

}  // namespace orbita::maps
