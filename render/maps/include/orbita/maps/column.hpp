#pragma once
// Column projections: the line-of-sight integral of the SPH interpolant (sample.hpp),
//   Sigma(x, y) = \int rho dw = sum_j m_j / h_j^2 Y(s_j / h_j)         (field "Density")
//   <A>(x, y) = sum_j m_j A_j Y_j / sum_j m_j Y_j                       (other fields:
//   mass-weighted)
// with Y the projected kernel (projected_kernel.hpp). Pixels hold the exact pixel average, so the
// image integral of Sigma is the gas mass inside the image to rounding error at any resolution.
#include <vector>

#include "orbita/maps/map2d.hpp"
#include "orbita/maps/options.hpp"
#include "orbita/maps/plane_spec.hpp"
#include "orbita/maps/projected_kernel.hpp"
#include "orbita/maps/sample.hpp"

namespace orbita::maps {

// How column projections deposit particles much larger than a pixel.
//   direct:  every particle on the image itself (pixel averages to ~1e-5 of the particle's peak;
//            work ~ sum over particles of (4 h / pixel)^2).
//   pyramid: particles with h > 8 pixels on a level 2^l coarser where h is 4..8 pixels, with the
//            same exact-mass deposit; levels added into the image by a conservative refinement,
//            exact for maps polynomial of degree 4, with a positivity limiter. Same mass in the
//            image to rounding; pixel values differ from direct by up to ~1e-3 of the large
//            particles' peaks (tests bound it); work bounded by ~1000 pixels per particle.
enum class ColumnMethod { direct, pyramid };

// Column projection with `weight` (ProjectionWeight, options.hpp; 0 where no particle reaches).
Map2D column_map(const SphSample& p, const PlaneSpec& s, const ProjectedKernel& k,
                 ColumnMethod method = ColumnMethod::pyramid,
                 ProjectionWeight weight = ProjectionWeight::mass);
// Column density of arbitrary per-particle weights: sum_j weight_j exact-pixel-average Y_j / h_j^2
// (weights = m_j gives Sigma). Exposed for tests and other projections.
Map2D column_sum(const SphSample& p, const std::vector<double>& weight, const PlaneSpec& s,
                 const ProjectedKernel& k, ColumnMethod method = ColumnMethod::pyramid);

}  // namespace orbita::maps
