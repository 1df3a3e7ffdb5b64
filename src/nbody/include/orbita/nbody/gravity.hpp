#pragma once
// Newtonian point-mass gravity by direct summation (the lecture's N-body Hamiltonian,
//   H = sum_i p_i^2 / (2 m_i) - sum_{i<j} G m_i m_j / r_ij,
// gives a_i = -sum_{j != i} G m_j (x_i - x_j) / r_ij^3). Massive bodies occupy [0, nm), test
// particles [nm, n): they feel the massive bodies and exert nothing.
#include <Eigen/Geometry>  // cross products
#include <cstddef>

#include "orbita/core/particles.hpp"

namespace orbita::nbody {

// Fills a[0..n). Threaded over test particles (OpenMP) when there are many.
void direct_accelerations(double G, std::size_t nm, std::size_t n, const double* m, const Vec3* x,
                          Vec3* a);

// Total energy sum m v^2 / 2 - sum_{i<j} G m_i m_j / r_ij of the massive bodies.
double total_energy(const PointMasses& b, double G = 1.0);
Vec3 total_momentum(const PointMasses& b);
Vec3 total_angular_momentum(const PointMasses& b);

}  // namespace orbita::nbody
