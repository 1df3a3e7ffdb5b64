#pragma once
// SPH interpolation of gas particles onto pixels and cells, each particle with its own smoothing
// length h_j and the run's kernel W (Monaghan 1992, ARA&A 30, 543; Price 2007, PASA 24, 159):
//   A(r) = sum_j (m_j / rho_j) A_j W(|r - r_j|, h_j)          (slice, 3D grid)
//   rho(r) = sum_j m_j W(|r - r_j|, h_j)                      (field "Density": no rho_j needed)
//   Shepard-normalised: A(r) / sum_j (m_j / rho_j) W(|r - r_j|, h_j)
// Column projections integrate along the line of sight w:
//   Sigma(x, y) = \int rho dw = sum_j m_j / h_j^2 Y(s_j / h_j)         (field "Density")
//   <A>(x, y) = sum_j m_j A_j Y_j / sum_j m_j Y_j                       (other fields:
//   mass-weighted)
// Column pixels hold the exact pixel average (ProjectedKernel), so the image integral of Sigma is
// the gas mass inside the image to rounding error at any resolution. Slices and grids sample the
// interpolant at pixel/cell centres. All maps are OpenMP threaded over particles, each thread
// writing its own image, the images summed at the end.
#include <string>
#include <vector>

#include "orbita/core/field.hpp"
#include "orbita/kernels/kind.hpp"
#include "orbita/render/grid.hpp"
#include "orbita/render/image.hpp"
#include "orbita/render/options.hpp"
#include "orbita/render/projected_kernel.hpp"

namespace orbita::render {

// The arrays the interpolators need, in image-plane coordinates (u, v) and depth w.
struct SphSample {
  std::vector<double> u, v, w, m, h, rho, a;  // a: the mapped field (empty for "Density")
  bool density = true;                        // mapping "Density" itself
  std::string field, units_hint;
};

// Gathers gas particles for mapping `field` along `axis`. `field` is a scalar dataset name, or a
// vector one with ".x", ".y", ".z" or ".norm" ("Velocities.norm"). Needs Coordinates, Masses and
// SmoothingLength, and Density unless the field is Density. Throws InputError naming what is
// missing or the available fields.
SphSample gather(const ParticleGroupView& gas, const std::string& field, Axis axis);

// Pixels of the image plane: nx x ny covering [x0, x1] x [y0, y1]; slice at depth w0.
struct PlaneSpec {
  int nx = 256, ny = 256;
  double x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  double w0 = 0;
};

// How column projections deposit particles much larger than a pixel.
//   direct:  every particle on the image itself (pixel averages to ~1e-5 of the particle's peak;
//            work ~ sum over particles of (4 h / pixel)^2).
//   pyramid: particles with h > 6 pixels on a level 2^l coarser where h is 3..6 pixels, with the
//            same exact-mass deposit; levels added into the image by a conservative limited
//            piecewise-linear prolongation. Same mass in the image to rounding; pixel values
//            differ from direct by O((pixel / h)^2) of the large particles' peaks (tests bound
//            it); work bounded by ~600 pixels per particle.
enum class ColumnMethod { direct, pyramid };

// Column projection with `weight` (ProjectionWeight, options.hpp; 0 where no particle reaches).

Map2D column_map(const SphSample& p, const PlaneSpec& s, const ProjectedKernel& k,
                 ColumnMethod method = ColumnMethod::pyramid,
                 ProjectionWeight weight = ProjectionWeight::mass);
// Column density of arbitrary per-particle weights: sum_j weight_j exact-pixel-average Y_j / h_j^2
// (weights = m_j gives Sigma). Exposed for tests and other projections.
Map2D column_sum(const SphSample& p, const std::vector<double>& weight, const PlaneSpec& s,
                 const ProjectedKernel& k, ColumnMethod method = ColumnMethod::pyramid);

// Cross-section at depth w0.
Map2D slice_map(const SphSample& p, const PlaneSpec& s, kernels::KernelKind kernel, bool shepard);

// 3D grid of cell centres over `g.n`, `g.lo`, `g.hi` (the values are overwritten), in (u, v, w)
// coordinates of the sample.
void grid_map(const SphSample& p, Grid3D& g, kernels::KernelKind kernel, bool shepard);

}  // namespace orbita::render
