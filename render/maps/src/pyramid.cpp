// Multi-resolution levels of column maps (pyramid.hpp).
#include "pyramid.hpp"

#include <algorithm>

namespace orbita::maps::detail {
namespace {

// Conservative refinement by two along a line of cell averages c (stride st, n cells): the right
// child of cell i averages c_i + D_i, the left one c_i - D_i, with D from the unique quartic
// whose averages over five neighbouring cells are those cells' values (average-interpolating
// subdivision, Donoho 1992; Harten's reconstruction via primitive function). Interior:
//   D_i = [22 (c_{i+1} - c_{i-1}) - 3 (c_{i+2} - c_{i-2})] / 128,
// shifted one-sided five-cell stencils at the two cells next to each end (same quartic
// exactness, coefficients from the same moment conditions). Fewer than five cells: the
// quadratic version (c_{i+1} - c_{i-1}) / 8, one-sided at the ends, or zero for one cell.
inline double refine_delta(const double* c, int i, int n, std::ptrdiff_t st) {
  auto at = [&](int o) { return c[o * st]; };
  if (n >= 5) {
    if (i >= 2 && i + 2 < n) return (22 * (at(1) - at(-1)) - 3 * (at(2) - at(-2))) / 128;
    if (i == 0) return (-65 * at(0) + 122 * at(1) - 88 * at(2) + 38 * at(3) - 7 * at(4)) / 128;
    if (i == 1) return (-7 * at(-1) - 30 * at(0) + 52 * at(1) - 18 * at(2) + 3 * at(3)) / 128;
    if (i == n - 2) return (-3 * at(-3) + 18 * at(-2) - 52 * at(-1) + 30 * at(0) + 7 * at(1)) / 128;
    return (7 * at(-4) - 38 * at(-3) + 88 * at(-2) - 122 * at(-1) + 65 * at(0)) / 128;
  }
  if (n == 1) return 0.0;
  if (n == 2) return (i == 0 ? at(1) - at(0) : at(0) - at(-1)) / 4;
  if (i == 0) return (-3 * at(0) + 4 * at(1) - at(2)) / 8;
  if (i == n - 1) return (3 * at(0) - 4 * at(-1) + at(-2)) / 8;
  return (at(1) - at(-1)) / 8;
}

}  // namespace

Pyramid make_pyramid(const PlaneSpec& s, const std::vector<double>& h, bool enabled) {
  Pyramid py;
  py.nx[0] = s.nx, py.ny[0] = s.ny, py.offset[0] = 0;
  py.offset[1] = std::size_t(s.nx) * s.ny;
  if (!enabled) return py;
  double hmax = 0;
  for (double x : h) hmax = std::max(hmax, x);
  const double pixel = std::min((s.x1 - s.x0) / s.nx, (s.y1 - s.y0) / s.ny);
  // Coarser levels only while both sides halve exactly (coarse pixels tile the image) and a level
  // can hold a particle: the largest h needs no level beyond log2(hmax / (K pixel)) + 1.
  while (py.levels < kMaxLevels && py.nx[py.levels - 1] % 2 == 0 && py.ny[py.levels - 1] % 2 == 0 &&
         py.nx[py.levels - 1] >= 4 && py.ny[py.levels - 1] >= 4 &&
         hmax > kPyramidHOverPixel * pixel * double(1 << (py.levels - 1))) {
    const int l = py.levels++;
    py.nx[l] = py.nx[l - 1] / 2, py.ny[l] = py.ny[l - 1] / 2;
    py.offset[l + 1] = py.offset[l] + std::size_t(py.nx[l]) * py.ny[l];
  }
  return py;
}

// Adds to the fine level (2 cnx x 2 cny) the conservative prolongation of the coarse level
// (cnx x cny), the tensor product of refine_delta: child (a, b) in {-1, 1}^2 of coarse pixel C
// gets  C + a Dx + b Dy + a b Dxy  (Dxy = the y-refinement of the Dx field). The four children
// average exactly C, so each coarse pixel's mass is kept to rounding; the child averages are exact
// for maps polynomial of degree 4 in each direction, so the error is O((pixel / h)^5) of a
// particle's peak. Where a child would be negative (support edges; C >= 0) the three deltas are
// scaled down together until the smallest child is 0 (a Zhang & Shu 2010, J. Comp. Phys. 229,
// 3091, style positivity limiter; conservation unaffected).
void prolong_add(const double* coarse, int cnx, int cny, double* fine, std::vector<double>& dx) {
  const int fnx = 2 * cnx;
  dx.resize(std::size_t(cnx) * cny);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < cny; ++j)
    for (int i = 0; i < cnx; ++i) {
      const std::size_t q = std::size_t(j) * cnx + i;
      dx[q] = refine_delta(coarse + q, i, cnx, 1);
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j < cny; ++j) {
    double* f0 = fine + std::size_t(2 * j) * fnx;
    double* f1 = f0 + fnx;
    for (int i = 0; i < cnx; ++i) {
      const std::size_t q = std::size_t(j) * cnx + i;
      const double c = coarse[q];
      double ax = dx[q], ay = refine_delta(coarse + q, j, cny, cnx),
             axy = refine_delta(dx.data() + q, j, cny, cnx);
      const double dmin = std::min(std::min(-ax - ay + axy, ax - ay - axy),
                                   std::min(-ax + ay - axy, ax + ay + axy));
      if (c >= 0 && c + dmin < 0) {
        const double r = c / -dmin;
        ax *= r, ay *= r, axy *= r;
      }
      f0[2 * i] += c - ax - ay + axy;
      f0[2 * i + 1] += c + ax - ay - axy;
      f1[2 * i] += c - ax + ay - axy;
      f1[2 * i + 1] += c + ax + ay + axy;
    }
  }
}

}  // namespace orbita::maps::detail
