// Column projection with exact pixel integrals (projected_kernel.hpp for the method): particles
// deposited on the image or a coarser level (pyramid.hpp) by pixel_deposit.hpp, the levels
// refined back onto the image.
#include "orbita/maps/column.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "orbita/core/errors.hpp"
#include "pixel_deposit.hpp"
#include "pyramid.hpp"
#include "thread_images.hpp"
#include "tile_order.hpp"

namespace orbita::maps {
namespace {

void check(const PlaneSpec& s) {
  if (s.nx < 1 || s.ny < 1 || !(s.x1 > s.x0) || !(s.y1 > s.y0))
    throw InputError("render: empty image plane");
}

}  // namespace

Map2D column_sum(const SphSample& p, const std::vector<double>& weight, const PlaneSpec& s,
                 const ProjectedKernel& k, ColumnMethod method) {
  check(s);
  if (weight.size() != p.u.size()) throw InputError("render: column_sum weights size mismatch");
  Map2D out{s.nx, s.ny, s.x0, s.x1, s.y0, s.y1, {}};
  const detail::Pyramid py = detail::make_pyramid(s, p.h, method == ColumnMethod::pyramid);
  const double pixel = std::min((s.x1 - s.x0) / s.nx, (s.y1 - s.y0) / s.ny);
  PlaneSpec level_spec[detail::kMaxLevels];
  for (int l = 0; l < py.levels; ++l)
    level_spec[l] = s, level_spec[l].nx = py.nx[l], level_spec[l].ny = py.ny[l];
  detail::ThreadImages images(py.offset[py.levels], 1);
  const std::vector<std::size_t> order = detail::tile_order(p, s);
  const auto n = std::ptrdiff_t(p.u.size());
  // The particles copied in tile order, one record each: the deposit loop then reads them
  // sequentially. Read through `order` there, each particle's four arrays would be four cache
  // misses that the deposit's long pixel loops leave exposed (5 % of the time); in this copy loop
  // the loads are independent and overlap.
  struct Record {
    double u, v, h, weight;
  };
  // Not value-initialised: every record is written below (no 32 bytes x n memset first).
  const auto rec = std::make_unique_for_overwrite<Record[]>(p.u.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t jj = 0; jj < n; ++jj) {
    const std::size_t j = order[jj];
    rec[jj] = {p.u[j], p.v[j], p.h[j], weight[j]};
  }
#pragma omp parallel
  {
    detail::Scratch sc;
    double* img = images.mine(0);
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t jj = 0; jj < n; ++jj)
      if (const Record& r = rec[jj]; r.weight != 0) {
        const int l = detail::level_of(py, r.h, pixel);
        detail::deposit(k, level_spec[l], r.u, r.v, r.h, r.weight, img + py.offset[l], sc);
      }
  }
  std::vector<double> all;
  images.merge(0, all);
  std::vector<double> slopes;
  for (int l = py.levels - 1; l > 0; --l)
    detail::prolong_add(all.data() + py.offset[l], py.nx[l], py.ny[l],
                        all.data() + py.offset[l - 1], slopes);
  all.resize(py.offset[1]);
  out.v = std::move(all);
  return out;
}

Map2D column_map(const SphSample& p, const PlaneSpec& s, const ProjectedKernel& k,
                 ColumnMethod method, ProjectionWeight weight) {
  const bool by_rho = weight == ProjectionWeight::density;
  if (by_rho && p.rho.size() != p.m.size())
    throw InputError("render: a density-weighted projection needs the particles' Density");
  // Denominator weights w_j (m_j or m_j rho_j) and numerator weights w_j A_j (A = rho for the
  // density-weighted Density map): <A> = sum w A Y / sum w Y.
  std::vector<double> w(p.m.size());
  for (std::size_t j = 0; j < w.size(); ++j)
    w[j] = by_rho && !p.density ? p.m[j] * p.rho[j] : p.m[j];
  Map2D den = column_sum(p, w, s, k, method);
  if (p.density && !by_rho) return den;  // Sigma
  const std::vector<double>& a = p.density ? p.rho : p.a;
  double amin = INFINITY, amax = -INFINITY;
  for (std::size_t j = 0; j < w.size(); ++j) {
    w[j] *= a[j];
    amin = std::min(amin, a[j]), amax = std::max(amax, a[j]);
  }
  Map2D num = column_sum(p, w, s, k, method);
  // A mean with non-negative weights lies within [min A, max A]. The pyramid's limited
  // prolongation is not linear, so where the weights fade out (den -> 0 at the edge of the gas)
  // num/den of two of its maps can leave that range: pixels whose weight is below 1e-12 of the
  // largest are empty (0) and the others are held to the range.
  const double dmax = den.v.empty() ? 0.0 : *std::max_element(den.v.begin(), den.v.end());
  for (std::size_t q = 0; q < num.v.size(); ++q)
    num.v[q] = den.v[q] > 1e-12 * dmax ? std::clamp(num.v[q] / den.v[q], amin, amax) : 0.0;
  return num;
}

}  // namespace orbita::maps
