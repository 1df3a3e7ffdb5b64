// Column projection with exact pixel integrals (projected_kernel.hpp for the method).
#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/render/interpolate.hpp"
#include "thread_images.hpp"

namespace orbita::render {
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
//   Phi(i+1,j+1) - Phi(i,j+1) - Phi(i+1,j) + Phi(i,j) + Psi(i+1,j+1) - Psi(i+1,j) - Psi(i,j+1) + Psi(i,j).
struct Scratch {
  std::vector<double> X, Y, phi, psi, val;
  std::vector<ProjectedKernel::Line> hline, vline;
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
  sc.phi.resize(std::size_t(ni) * nj), sc.psi.resize(std::size_t(ni) * nj);
  for (int b = 0; b < nj; ++b)
    for (int a = 0; a < ni; ++a) {
      const std::size_t q = std::size_t(b) * ni + a;
      sc.phi[q] = std::copysign(1.0, sc.Y[b]) * k.G(sc.hline[b], sc.X[a]);
      sc.psi[q] = std::copysign(1.0, sc.X[a]) * k.G(sc.vline[a], sc.Y[b]);
    }
  const double scale = weight / (dx * dy);
  for (int b = 0; b + 1 < nj; ++b) {
    double* row = img + std::size_t(bx.j0 + b) * s.nx + bx.i0;
    const double* p0 = sc.phi.data() + std::size_t(b) * ni;
    const double* p1 = p0 + ni;
    const double* q0 = sc.psi.data() + std::size_t(b) * ni;
    const double* q1 = q0 + ni;
    for (int a = 0; a + 1 < ni; ++a) {
      const double frac = (p1[a + 1] - p1[a]) - (p0[a + 1] - p0[a]) + (q1[a + 1] - q0[a + 1]) -
                          (q1[a] - q0[a]);
      row[a] += scale * frac;
    }
  }
}

// Large particles: the pixel average of Y by the 2 x 2 Gauss rule (error ~ (pixel/h)^4), then
// rescaled so that the particle deposits exactly weight x (its exact fraction in the pixel box).
void deposit_sampled(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                     double weight, const PixelBox& bx, double* img, Scratch& sc) {
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny, hinv = 1.0 / h;
  const double g = 0.5 / std::sqrt(3.0);  // Gauss points at the pixel centre +- g dx
  const int ni = bx.i1 - bx.i0, nj = bx.j1 - bx.j0;
  sc.val.resize(std::size_t(ni) * nj);
  double sum = 0;
  for (int b = 0; b < nj; ++b) {
    const double cy = s.y0 + (bx.j0 + b + 0.5) * dy - v;
    const double ya = (cy - g * dy) * hinv, yb = (cy + g * dy) * hinv;
    for (int a = 0; a < ni; ++a) {
      const double cx = s.x0 + (bx.i0 + a + 0.5) * dx - u;
      const double xa = (cx - g * dx) * hinv, xb = (cx + g * dx) * hinv;
      const double y = 0.25 * (k.Y(std::sqrt(xa * xa + ya * ya)) + k.Y(std::sqrt(xb * xb + ya * ya)) +
                               k.Y(std::sqrt(xa * xa + yb * yb)) + k.Y(std::sqrt(xb * xb + yb * yb)));
      sc.val[std::size_t(b) * ni + a] = y;
      sum += y;
    }
  }
  if (!(sum > 0)) return;
  const double frac = rectangle_fraction(k, (s.x0 + bx.i0 * dx - u) * hinv,
                                         (s.x0 + bx.i1 * dx - u) * hinv,
                                         (s.y0 + bx.j0 * dy - v) * hinv,
                                         (s.y0 + bx.j1 * dy - v) * hinv);
  const double scale = weight * frac / (sum * dx * dy);
  for (int b = 0; b < nj; ++b) {
    double* row = img + std::size_t(bx.j0 + b) * s.nx + bx.i0;
    const double* val = sc.val.data() + std::size_t(b) * ni;
    for (int a = 0; a < ni; ++a) row[a] += scale * val[a];
  }
}

// Large particles on square pixels: corrected midpoint rule in q^2 (no square roots), rescaled to
// the exact fraction like deposit_sampled.
void deposit_midpoint(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                      double weight, const PixelBox& bx, double* img, Scratch& sc) {
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny, hinv = 1.0 / h;
  const double a2_24 = dx * dx * hinv * hinv / 24.0;
  const int ni = bx.i1 - bx.i0, nj = bx.j1 - bx.j0;
  sc.val.resize(std::size_t(ni) * nj);
  sc.X.resize(ni);
  for (int a = 0; a < ni; ++a) {
    const double x = (s.x0 + (bx.i0 + a + 0.5) * dx - u) * hinv;
    sc.X[a] = x * x;
  }
  double sum = 0;
  const double R = k.radius();
  for (int b = 0; b < nj; ++b) {
    const double y = (s.y0 + (bx.j0 + b + 0.5) * dy - v) * hinv, y2 = y * y;
    double* val = sc.val.data() + std::size_t(b) * ni;
    std::fill(val, val + ni, 0.0);
    if (y2 >= R * R) continue;
    // Only the pixel centres on this row's chord of the support: |x| < sqrt(R^2 - y^2).
    const double chord = std::sqrt(R * R - y2) * h;
    const int a0 = std::max(0, int(std::ceil((u - chord - s.x0) / dx - 0.5)) - bx.i0);
    const int a1 = std::min(ni, int(std::floor((u + chord - s.x0) / dx - 0.5)) + 1 - bx.i0);
    double row_sum = 0;
    for (int a = a0; a < a1; ++a) {
      const double w = k.pixel_average_q2(sc.X[a] + y2, a2_24);
      val[a] = w;
      row_sum += w;
    }
    sum += row_sum;
  }
  if (!(sum > 0)) return;
  const double frac = rectangle_fraction(k, (s.x0 + bx.i0 * dx - u) * hinv,
                                         (s.x0 + bx.i1 * dx - u) * hinv,
                                         (s.y0 + bx.j0 * dy - v) * hinv,
                                         (s.y0 + bx.j1 * dy - v) * hinv);
  const double scale = weight * frac / (sum * dx * dy);
  for (int b = 0; b < nj; ++b) {
    double* row = img + std::size_t(bx.j0 + b) * s.nx + bx.i0;
    const double* val = sc.val.data() + std::size_t(b) * ni;
    for (int a = 0; a < ni; ++a) row[a] += scale * val[a];
  }
}

void deposit(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
             double weight, double* img, Scratch& sc) {
  const double dx = (s.x1 - s.x0) / s.nx, dy = (s.y1 - s.y0) / s.ny;
  const PixelBox bx = pixel_box(s, u, v, k.radius() * h, dx, dy);
  if (bx.empty()) return;
  const double pixel = std::min(dx, dy);
  const bool square = std::abs(dx - dy) <= 1e-12 * pixel;
  if (h <= kExactMaxHOverPixel * pixel) deposit_exact(k, s, u, v, h, weight, bx, img, sc);
  else if (h <= kGaussMaxHOverPixel * pixel || !square)
    deposit_sampled(k, s, u, v, h, weight, bx, img, sc);
  else deposit_midpoint(k, s, u, v, h, weight, bx, img, sc);
}

}  // namespace

Map2D column_sum(const SphSample& p, const std::vector<double>& weight, const PlaneSpec& s,
                 const ProjectedKernel& k) {
  check(s);
  if (weight.size() != p.u.size()) throw InputError("render: column_sum weights size mismatch");
  Map2D out{s.nx, s.ny, s.x0, s.x1, s.y0, s.y1, {}};
  detail::ThreadImages images(std::size_t(s.nx) * s.ny, 1);
  const auto n = std::ptrdiff_t(p.u.size());
#pragma omp parallel
  {
    Scratch sc;
    double* img = images.mine(0);
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t j = 0; j < n; ++j)
      if (weight[j] != 0) deposit(k, s, p.u[j], p.v[j], p.h[j], weight[j], img, sc);
  }
  images.merge(0, out.v);
  return out;
}

Map2D column_map(const SphSample& p, const PlaneSpec& s, const ProjectedKernel& k) {
  Map2D sigma = column_sum(p, p.m, s, k);
  if (p.density) return sigma;
  // Mass-weighted line-of-sight average: sum m A Y / sum m Y.
  std::vector<double> ma(p.m.size());
  for (std::size_t j = 0; j < ma.size(); ++j) ma[j] = p.m[j] * p.a[j];
  Map2D num = column_sum(p, ma, s, k);
  for (std::size_t q = 0; q < num.v.size(); ++q)
    num.v[q] = sigma.v[q] > 0 ? num.v[q] / sigma.v[q] : 0.0;
  return num;
}

}  // namespace orbita::render
