#pragma once
// Smoothing lengths for particles that carry none (dark matter, collisionless stars), so that
// they can be projected with the SPH kernel like gas: h_i = d_k(i) / R, d_k the distance to the
// k-th nearest other particle of the same set and R the kernel's support radius in units of h
// (2 for the cubic spline), so that particle i's kernel just reaches its k-th neighbour (as
// SPLASH and py-sphviewer smooth N-body particles). For a uniform density n the expected count
// within R h is k:  (4/3) pi (R h)^3 n = k  (Poisson: E[d_k^3] (4/3) pi n = k exactly).
// k-d tree search (no dependency on orbita::sph), OpenMP threaded over particles.
#include <vector>

#include "orbita/core/field.hpp"

namespace orbita::maps {

inline constexpr int kDefaultNeighbours = 32;

// h of each of the n points (x, y, z). A set with at most k points gets every h from its
// largest pairwise extent (the k-th neighbour does not exist): d = that extent. Throws
// InputError when k < 1 or support_radius <= 0.
std::vector<double> knn_smoothing_lengths(const std::vector<double>& x,
                                          const std::vector<double>& y,
                                          const std::vector<double>& z, double support_radius,
                                          int k = kDefaultNeighbours);

// The same for a particle group's "Coordinates" (InputError when it has none).
std::vector<double> knn_smoothing_lengths(const ParticleGroupView& g, double support_radius,
                                          int k = kDefaultNeighbours);

}  // namespace orbita::maps
