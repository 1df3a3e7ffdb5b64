#pragma once
// Canonical coordinate sets of the Wisdom-Holman splittings, on flat arrays of n bodies with the
// massive bodies first (masses m[0..n), m[0] > 0). The same linear maps apply to positions,
// velocities and accelerations.
//
// Jacobi (Wisdom & Holman 1991, eq. 9): eta_i = sum_{j<=i} m_j,
//   x'_0 = centre of mass,  x'_i = x_i - (1/eta_{i-1}) sum_{j<i} m_j x_j   (i >= 1).
// Democratic heliocentric (Duncan, Levison & Lee 1998): heliocentric positions and barycentric
// velocities, Q_0 = centre of mass, Q_i = x_i - x_0, V_0 = centre-of-mass velocity, V_i = v_i.
#include <cstddef>

#include "orbita/core/vec3.hpp"

namespace orbita::nbody {

void inertial_to_jacobi(std::size_t n, const double* m, const Vec3* x, Vec3* xj);
void jacobi_to_inertial(std::size_t n, const double* m, const Vec3* xj, Vec3* x);

// Positions: Q_i = x_i - x_0. Velocities: V_i = v_i - v_cm. Index 0 holds the centre of mass.
void inertial_to_democratic(std::size_t n, const double* m, const Vec3* x, const Vec3* v, Vec3* Q,
                            Vec3* V);
void democratic_to_inertial(std::size_t n, const double* m, const Vec3* Q, const Vec3* V, Vec3* x,
                            Vec3* v);

}  // namespace orbita::nbody
