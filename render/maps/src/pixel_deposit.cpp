// Choice of a particle's deposit branch by its size in pixels (pixel_deposit.hpp).
#include "pixel_deposit.hpp"

#include <algorithm>
#include <cmath>

namespace orbita::maps::detail {
namespace {

// Particles with h up to 3 pixels use exact edge sums (their table error grows like
// (h / pixel)^2); up to 5 pixels the 2x2 Gauss rule; larger ones the corrected midpoint rule
// (one table look-up per pixel, error O((pixel / h)^4): 2e-5 of the peak at 7 pixels, 6e-7 at
// 19, against 1.4e-5 for Gauss at 4 pixels). Both sampled branches are rescaled to the
// exact mass.
constexpr double kExactMaxHOverPixel = 3.0;
constexpr double kGaussMaxHOverPixel = 5.0;

}  // namespace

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

}  // namespace orbita::maps::detail
