// Column projection with exact pixel integrals (projected_kernel.hpp for the method).
#include "orbita/maps/column.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "orbita/core/errors.hpp"
#include "thread_images.hpp"
#include "tile_order.hpp"

namespace orbita::maps {
namespace {

void check(const PlaneSpec& s) {
  if (s.nx < 1 || s.ny < 1 || !(s.x1 > s.x0) || !(s.y1 > s.y0))
    throw InputError("render: empty image plane");
}

// Adds weight / (dx dy) x (exact fraction of the projected kernel in each pixel) for one particle
// to `img`. Vertex values on the grid lines bounding the particle's pixels:
//   Phi(i, j) = sign(Y_j) G(|Y_j|, X_i) on the horizontal line through vertex (i, j),
//   Psi(i, j) = sign(X_i) G(|X_i|, Y_j) on the vertical one,
// with (X_i, Y_j) the vertex relative to the particle in units of h. The counter-clockwise edge sum
// of the signed triangle integrals of pixel (i, j) is
//   Phi(i+1,j+1) - Phi(i,j+1) - Phi(i+1,j) + Phi(i,j) + Psi(i+1,j+1) - Psi(i+1,j) - Psi(i,j+1) +
//   Psi(i,j).
struct Scratch {
  std::vector<double> X, Y, phi, psi, val;
  std::vector<ProjectedKernel::Line> hline, vline;
  std::vector<int> span;
};

// Particles with h up to 3 pixels use exact edge sums (their table error grows like
// (h / pixel)^2); up to 5 pixels the 2x2 Gauss rule; larger ones the corrected midpoint rule
// (one table look-up per pixel, error O((pixel / h)^4): 2e-5 of the peak at 7 pixels, 6e-7 at
// 19, against 1.4e-5 for Gauss at 4 pixels). Both sampled branches are rescaled to the
// exact mass.
constexpr double kExactMaxHOverPixel = 3.0;
constexpr double kGaussMaxHOverPixel = 5.0;

// Exact fraction of the projected kernel in the rectangle [X0, X1] x [Y0, Y1] (units of h,
// relative to the particle): the four-edge sum of one pixel.
double rectangle_fraction(const ProjectedKernel& k, double X0, double X1, double Y0, double Y1) {
  const auto h0 = k.line(std::abs(Y0)), h1 = k.line(std::abs(Y1));
  const auto v0 = k.line(std::abs(X0)), v1 = k.line(std::abs(X1));
  auto phi = [&](const ProjectedKernel::Line& l, double Y, double X) {
    return std::copysign(1.0, Y) * k.G(l, X);
  };
  return (phi(h1, Y1, X1) - phi(h1, Y1, X0)) - (phi(h0, Y0, X1) - phi(h0, Y0, X0)) +
         (phi(v1, X1, Y1) - phi(v1, X1, Y0)) - (phi(v0, X0, Y1) - phi(v0, X0, Y0));
}

// Pixel range [i0, i1) x [j0, j1) touched by a support of radius R around (u, v), clipped.
struct PixelBox {
  int i0, i1, j0, j1;
  bool empty() const { return i0 >= i1 || j0 >= j1; }
};
PixelBox pixel_box(const PlaneSpec& s, double u, double v, double R, double dx, double dy) {
  return {std::max(0, int(std::floor((u - R - s.x0) / dx))),
          std::min(s.nx, int(std::floor((u + R - s.x0) / dx)) + 1),
          std::max(0, int(std::floor((v - R - s.y0) / dy))),
          std::min(s.ny, int(std::floor((v + R - s.y0) / dy)) + 1)};
}

void deposit_exact(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                   double weight, const PixelBox& bx, double* img, Scratch& sc) {
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny;
  const int ni = bx.i1 - bx.i0 + 1, nj = bx.j1 - bx.j0 + 1;  // vertices
  const double hinv = 1.0 / h;
  sc.X.resize(ni), sc.Y.resize(nj), sc.hline.resize(nj), sc.vline.resize(ni);
  for (int a = 0; a < ni; ++a) {
    sc.X[a] = (s.x0 + (bx.i0 + a) * dx - u) * hinv;
    sc.vline[a] = k.line(std::abs(sc.X[a]));
  }
  for (int b = 0; b < nj; ++b) {
    sc.Y[b] = (s.y0 + (bx.j0 + b) * dy - v) * hinv;
    sc.hline[b] = k.line(std::abs(sc.Y[b]));
  }
  // Pixels of row b that meet the support disc (radius R): [lo[b], hi[b]). The others hold
  // exactly zero kernel; their edge sums are sums of F_max atan differences that cancel to
  // rounding, so leaving them out changes the deposited mass by rounding only. Only the vertices
  // of the kept pixels are evaluated.
  const double R = k.radius();
  sc.span.assign(2 * std::size_t(nj), 0);
  for (int b = 0; b + 1 < nj; ++b) {
    const double ymin = (sc.Y[b] <= 0 && sc.Y[b + 1] >= 0)
                            ? 0.0
                            : std::min(std::abs(sc.Y[b]), std::abs(sc.Y[b + 1]));
    if (ymin >= R) continue;
    const double c = std::sqrt(R * R - ymin * ymin);
    int lo = 0, hi = ni - 1;
    while (lo < ni - 1 && sc.X[lo + 1] <= -c) ++lo;
    while (hi > lo && sc.X[hi - 1] >= c) --hi;
    sc.span[2 * b] = lo, sc.span[2 * b + 1] = hi;
  }
  sc.phi.resize(std::size_t(ni) * nj), sc.psi.resize(std::size_t(ni) * nj);
  constexpr double kHalfPi = 1.5707963267948966192;
  for (int b = 0; b < nj; ++b) {
    // Vertices on line b serve the pixel rows b - 1 and b.
    int lo = ni, hi = 0;
    for (int r = std::max(0, b - 1); r <= std::min(b, nj - 2); ++r)
      if (sc.span[2 * r + 1] > sc.span[2 * r])
        lo = std::min(lo, sc.span[2 * r]), hi = std::max(hi, sc.span[2 * r + 1]);
    const double Y = sc.Y[b], ay = std::abs(Y);
    for (int a = lo; a <= hi && a < ni; ++a) {
      const std::size_t q = std::size_t(b) * ni + a;
      const double X = sc.X[a], ax = std::abs(X);
      // One atan per vertex: atan(|X|/|Y|) + atan(|Y|/|X|) = pi/2.
      double tx = 0, ty = 0;  // atan(|X| / |Y|), atan(|Y| / |X|)
      if (ax > 0 && ay > 0) {
        if (ax <= ay)
          tx = std::atan(ax / ay), ty = kHalfPi - tx;
        else
          ty = std::atan(ay / ax), tx = kHalfPi - ty;
      }
      sc.phi[q] = std::copysign(1.0, Y) * k.G_atan(sc.hline[b], X, tx);
      sc.psi[q] = std::copysign(1.0, X) * k.G_atan(sc.vline[a], Y, ty);
    }
  }
  const double scale = weight / (dx * dy);
  for (int b = 0; b + 1 < nj; ++b) {
    double* row = img + std::size_t(bx.j0 + b) * s.nx + bx.i0;
    const double* p0 = sc.phi.data() + std::size_t(b) * ni;
    const double* p1 = p0 + ni;
    const double* q0 = sc.psi.data() + std::size_t(b) * ni;
    const double* q1 = q0 + ni;
    for (int a = sc.span[2 * b]; a < sc.span[2 * b + 1]; ++a) {
      const double frac =
          (p1[a + 1] - p1[a]) - (p0[a + 1] - p0[a]) + (q1[a + 1] - q0[a + 1]) - (q1[a] - q0[a]);
      row[a] += scale * frac;
    }
  }
}

// Adds the sampled pixel values sc.val, rescaled so that the particle deposits exactly its
// fraction inside the pixel box (the exact edge sums), into the image. `span` (per row [a0, a1))
// limits each row to the support's chord; null means whole rows.
void add_rescaled(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double hinv,
                  double weight, const PixelBox& bx, double sum, const int* span, double* img,
                  const Scratch& sc) {
  if (!(sum > 0)) return;
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny;
  const int ni = bx.i1 - bx.i0, nj = bx.j1 - bx.j0;
  // A pixel box holding the whole support (not clipped by the image) holds exactly the whole
  // kernel: its edge sum is F_max x 2 pi = 1 to rounding, so the eight G evaluations are skipped.
  const double R = k.radius() / hinv;
  const bool whole = s.x0 + bx.i0 * dx <= u - R && s.x0 + bx.i1 * dx >= u + R &&
                     s.y0 + bx.j0 * dy <= v - R && s.y0 + bx.j1 * dy >= v + R;
  const double frac =
      whole ? 1.0
            : rectangle_fraction(k, (s.x0 + bx.i0 * dx - u) * hinv, (s.x0 + bx.i1 * dx - u) * hinv,
                                 (s.y0 + bx.j0 * dy - v) * hinv, (s.y0 + bx.j1 * dy - v) * hinv);
  const double scale = weight * frac / (sum * dx * dy);
  for (int b = 0; b < nj; ++b) {
    double* row = img + std::size_t(bx.j0 + b) * s.nx + bx.i0;
    const double* val = sc.val.data() + std::size_t(b) * ni;
    const int a0 = span ? span[2 * b] : 0, a1 = span ? span[2 * b + 1] : ni;
    for (int a = a0; a < a1; ++a) row[a] += scale * val[a];
  }
}

// Large particles: the pixel average of Y by the 2 x 2 Gauss rule (error ~ (pixel/h)^4), then
// rescaled so that the particle deposits exactly weight x (its exact fraction in the pixel box).
// Y from its q^2 table: four look-ups per pixel from per-column and per-row squares.
void deposit_sampled(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                     double weight, const PixelBox& bx, double* img, Scratch& sc) {
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny, hinv = 1.0 / h;
  const double g = 0.5 / std::sqrt(3.0);  // Gauss points at the pixel centre +- g dx
  const int ni = bx.i1 - bx.i0, nj = bx.j1 - bx.j0;
  const ProjectedKernel::Q2Table T = k.q2_table();
  sc.val.resize(std::size_t(ni) * nj);
  sc.X.resize(2 * std::size_t(ni));
  // Squares in table units (q^2 x T.scale), once per column and per row.
  double* xa2 = sc.X.data();
  double* xb2 = xa2 + ni;
  for (int a = 0; a < ni; ++a) {
    const double cx = s.x0 + (bx.i0 + a + 0.5) * dx - u;
    const double xa = (cx - g * dx) * hinv, xb = (cx + g * dx) * hinv;
    xa2[a] = xa * xa * T.scale, xb2[a] = xb * xb * T.scale;
  }
  double sum = 0;
  const double R = k.radius() * h, dxinv = 1 / dx;
  sc.span.assign(2 * std::size_t(nj), 0);  // per row: the pixels meeting the support disc
  for (int b = 0; b < nj; ++b) {
    const double cy = s.y0 + (bx.j0 + b + 0.5) * dy - v;
    // Nearest |y| of the pixel row to the centre; pixels beyond the disc's chord there hold 0.
    const double ymin = std::max(0.0, std::abs(cy) - 0.5 * dy);
    if (ymin >= R) continue;
    const double chord = std::sqrt(R * R - ymin * ymin);
    const int a0 = std::max(0, int(std::floor((u - chord - s.x0) * dxinv)) - bx.i0);
    const int a1 = std::min(ni, int(std::floor((u + chord - s.x0) * dxinv)) + 1 - bx.i0);
    sc.span[2 * b] = a0, sc.span[2 * b + 1] = std::max(a0, a1);
    const double ya = (cy - g * dy) * hinv, yb = (cy + g * dy) * hinv;
    const double ya2 = ya * ya * T.scale, yb2 = yb * yb * T.scale;
    double* val = sc.val.data() + std::size_t(b) * ni;
    // The pixel values first, their sum in a separate (vector) loop: a running sum here would
    // chain every pixel to the previous one's addition.
    for (int a = a0; a < a1; ++a)
      val[a] = 0.25 *
               ((T.Y(xa2[a] + ya2) + T.Y(xb2[a] + ya2)) + (T.Y(xa2[a] + yb2) + T.Y(xb2[a] + yb2)));
    double row_sum = 0;
#pragma omp simd reduction(+ : row_sum)
    for (int a = a0; a < a1; ++a) row_sum += val[a];
    sum += row_sum;
  }
  add_rescaled(k, s, u, v, hinv, weight, bx, sum, sc.span.data(), img, sc);
}

// Large particles on square pixels: corrected midpoint rule in q^2 (no square roots), rescaled to
// the exact fraction like deposit_sampled.
void deposit_midpoint(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                      double weight, const PixelBox& bx, double* img, Scratch& sc) {
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny, hinv = 1.0 / h;
  const double a2_24 = dx * dx * hinv * hinv / 24.0;
  const int ni = bx.i1 - bx.i0, nj = bx.j1 - bx.j0;
  const ProjectedKernel::Q2Table T = k.q2_table();
  sc.val.resize(std::size_t(ni) * nj);
  sc.X.resize(ni);
  for (int a = 0; a < ni; ++a) {  // x^2 in table units
    const double x = (s.x0 + (bx.i0 + a + 0.5) * dx - u) * hinv;
    sc.X[a] = x * x * T.scale;
  }
  double sum = 0;
  const double R = k.radius(), dxinv = 1 / dx;
  sc.span.assign(2 * std::size_t(nj), 0);  // per row: the chord's [a0, a1)
  for (int b = 0; b < nj; ++b) {
    const double y = (s.y0 + (bx.j0 + b + 0.5) * dy - v) * hinv, y2 = y * y;
    double* val = sc.val.data() + std::size_t(b) * ni;
    if (y2 >= R * R) continue;
    // Only the pixel centres on this row's chord of the support: |x| < sqrt(R^2 - y^2).
    const double chord = std::sqrt(R * R - y2) * h;
    const int a0 = std::max(0, int(std::ceil((u - chord - s.x0) * dxinv - 0.5)) - bx.i0);
    const int a1 = std::min(ni, int(std::floor((u + chord - s.x0) * dxinv - 0.5)) + 1 - bx.i0);
    sc.span[2 * b] = a0, sc.span[2 * b + 1] = std::max(a0, a1);
    // Values first, then their sum in a vector loop (no addition chain through the pixels).
    const double* X2 = sc.X.data();
    const double y2s = y2 * T.scale;
    for (int a = a0; a < a1; ++a) val[a] = T.average(X2[a] + y2s, a2_24);
    double row_sum = 0;
#pragma omp simd reduction(+ : row_sum)
    for (int a = a0; a < a1; ++a) row_sum += val[a];
    sum += row_sum;
  }
  add_rescaled(k, s, u, v, hinv, weight, bx, sum, sc.span.data(), img, sc);
}

void deposit(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
             double weight, double* img, Scratch& sc) {
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny;
  const PixelBox bx = pixel_box(s, u, v, k.radius() * h, dx, dy);
  if (bx.empty()) return;
  const double pixel = std::min(dx, dy);
  const bool square = std::abs(dx - dy) <= 1e-12 * pixel;
  if (h <= kExactMaxHOverPixel * pixel)
    deposit_exact(k, s, u, v, h, weight, bx, img, sc);
  else if (h <= kGaussMaxHOverPixel * pixel || !square)
    deposit_sampled(k, s, u, v, h, weight, bx, img, sc);
  else
    deposit_midpoint(k, s, u, v, h, weight, bx, img, sc);
}

// Multi-resolution deposit. Level l has pixels 2^l times larger than the image's (same extent,
// nx / 2^l x ny / 2^l, so every coarse pixel is exactly 4^l image pixels). A particle with
// h > kPyramidHOverPixel image pixels goes to the finest level where h <= kPyramidHOverPixel
// coarse pixels (so it spans 3..6 coarse pixels in h, the sampled branches above), keeping its
// exact, mass-normalised deposit there. Work per particle is then bounded by ~(4 x 6 + 1)^2
// pixels whatever its size.
constexpr double kPyramidHOverPixel = 8.0;
constexpr int kMaxLevels = 12;

struct Pyramid {
  int levels = 1;  // level 0 = the image
  int nx[kMaxLevels], ny[kMaxLevels];
  std::size_t offset[kMaxLevels + 1];  // level l occupies [offset[l], offset[l+1])
};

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

// Level for smoothing length h (image pixel `pixel`).
int level_of(const Pyramid& py, double h, double pixel) {
  int l = 0;
  while (l + 1 < py.levels && h > kPyramidHOverPixel * pixel * double(1 << l)) ++l;
  return l;
}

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

}  // namespace

Map2D column_sum(const SphSample& p, const std::vector<double>& weight, const PlaneSpec& s,
                 const ProjectedKernel& k, ColumnMethod method) {
  check(s);
  if (weight.size() != p.u.size()) throw InputError("render: column_sum weights size mismatch");
  Map2D out{s.nx, s.ny, s.x0, s.x1, s.y0, s.y1, {}};
  const Pyramid py = make_pyramid(s, p.h, method == ColumnMethod::pyramid);
  const double pixel = std::min((s.x1 - s.x0) / s.nx, (s.y1 - s.y0) / s.ny);
  PlaneSpec level_spec[kMaxLevels];
  for (int l = 0; l < py.levels; ++l)
    level_spec[l] = s, level_spec[l].nx = py.nx[l], level_spec[l].ny = py.ny[l];
  detail::ThreadImages images(py.offset[py.levels], 1);
  const std::vector<std::size_t> order = detail::tile_order(p, s);
  const auto n = std::ptrdiff_t(p.u.size());
  // The particles copied in tile order, one record each: the deposit loop then reads them
  // sequentially. Read through `order` there, each particle's four arrays were four cache misses
  // that the deposit's long pixel loops left exposed (5 % of the time); in this copy loop the
  // loads are independent and overlap.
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
    Scratch sc;
    double* img = images.mine(0);
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t jj = 0; jj < n; ++jj)
      if (const Record& r = rec[jj]; r.weight != 0) {
        const int l = level_of(py, r.h, pixel);
        deposit(k, level_spec[l], r.u, r.v, r.h, r.weight, img + py.offset[l], sc);
      }
  }
  std::vector<double> all;
  images.merge(0, all);
  std::vector<double> slopes;
  for (int l = py.levels - 1; l > 0; --l)
    prolong_add(all.data() + py.offset[l], py.nx[l], py.ny[l], all.data() + py.offset[l - 1],
                slopes);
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
