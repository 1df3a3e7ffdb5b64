// Sampled pixel averages of the projected kernel for particles larger than a few pixels,
// rescaled to the exact mass (pixel_deposit.hpp).
#include <algorithm>
#include <cmath>

#include "pixel_deposit.hpp"

namespace orbita::maps::detail {
namespace {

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

}  // namespace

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

}  // namespace orbita::maps::detail
