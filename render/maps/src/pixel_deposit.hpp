#pragma once
// One particle's deposit of its projected kernel on the pixels of a column map, exact in mass:
// exact edge sums for particles up to a few pixels across (exact_deposit.cpp), sampled pixel
// averages rescaled to the exact mass for larger ones (sampled_deposit.cpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "orbita/maps/plane_spec.hpp"
#include "orbita/maps/projected_kernel.hpp"

namespace orbita::maps::detail {

// Per-thread work arrays, reused from particle to particle (vertex coordinates or squares, edge
// values phi/psi and their lines, sampled pixel values, per-row pixel spans).
struct Scratch {
  std::vector<double> X, Y, phi, psi, val;
  std::vector<ProjectedKernel::Line> hline, vline;
  std::vector<int> span;
};

// Pixel range [i0, i1) x [j0, j1) touched by a support of radius R around (u, v), clipped.
struct PixelBox {
  int i0, i1, j0, j1;
  bool empty() const { return i0 >= i1 || j0 >= j1; }
};
inline PixelBox pixel_box(const PlaneSpec& s, double u, double v, double R, double dx, double dy) {
  return {std::max(0, int(std::floor((u - R - s.x0) / dx))),
          std::min(s.nx, int(std::floor((u + R - s.x0) / dx)) + 1),
          std::max(0, int(std::floor((v - R - s.y0) / dy))),
          std::min(s.ny, int(std::floor((v + R - s.y0) / dy)) + 1)};
}

// Exact fraction of the projected kernel in the rectangle [X0, X1] x [Y0, Y1] (units of h,
// relative to the particle): the four-edge sum of one pixel.
double rectangle_fraction(const ProjectedKernel& k, double X0, double X1, double Y0, double Y1);

// Adds weight / (dx dy) x (exact fraction of the projected kernel in each pixel of `bx`) for one
// particle at (u, v) with smoothing length h to `img` (the s.nx x s.ny pixels of the level).
void deposit_exact(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                   double weight, const PixelBox& bx, double* img, Scratch& sc);
// The same mass from pixel averages of Y by the 2 x 2 Gauss rule (any pixel shape) or by the
// corrected midpoint rule (square pixels), rescaled to the exact fraction in the pixel box.
void deposit_sampled(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                     double weight, const PixelBox& bx, double* img, Scratch& sc);
void deposit_midpoint(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
                      double weight, const PixelBox& bx, double* img, Scratch& sc);

// One of the three by the particle's size in pixels (pixel_deposit.cpp).
void deposit(const ProjectedKernel& k, const PlaneSpec& s, double u, double v, double h,
             double weight, double* img, Scratch& sc);

}  // namespace orbita::maps::detail
