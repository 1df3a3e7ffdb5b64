// Exact pixel integrals of the projected kernel by edge sums (Petkova, Laibe & Bonnell 2018,
// J. Comp. Phys. 353, 300; projected_kernel.hpp for the method).
#include <algorithm>
#include <cmath>

#include "pixel_deposit.hpp"

namespace orbita::maps::detail {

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

// Adds weight / (dx dy) x (exact fraction of the projected kernel in each pixel) for one particle
// to `img`. Vertex values on the grid lines bounding the particle's pixels:
//   Phi(i, j) = sign(Y_j) G(|Y_j|, X_i) on the horizontal line through vertex (i, j),
//   Psi(i, j) = sign(X_i) G(|X_i|, Y_j) on the vertical one,
// with (X_i, Y_j) the vertex relative to the particle in units of h. The counter-clockwise edge sum
// of the signed triangle integrals of pixel (i, j) is
//   Phi(i+1,j+1) - Phi(i,j+1) - Phi(i+1,j) + Phi(i,j) + Psi(i+1,j+1) - Psi(i+1,j) - Psi(i,j+1) +
//   Psi(i,j).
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

}  // namespace orbita::maps::detail
