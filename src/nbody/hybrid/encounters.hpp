#pragma once
// Close-encounter and collision tests of the hybrid integrator.
#include <cstddef>
#include <string>
#include <vector>

#include "orbita/core/particles.hpp"
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody::detail {

// Hill radius of body i about body 0 (the lecture's R_H = a (m_i / m_0)^(1/3)), with a the current
// heliocentric distance (the osculating a is undefined on unbound orbits, exactly where it
// matters).
double hill_radius(double m0, double mi, const Vec3& xi, const Vec3& x0);

// True if two non-central bodies (at least one massive) are within
//   f * max(R_H,i, R_H,j) + |v_ij| * lookahead
// (the lookahead covers the approach during the coming step). Arrays in internal order (massive
// first, nm of them), body 0 central.
bool any_close_encounter(const double* m, std::size_t nm, std::size_t n, const Vec3* x,
                         const Vec3* v, double f, double lookahead);

// Merges every pair whose separation is below the sum of the radii (both radii > 0 or one body
// massless hitting a body with radius): mass, momentum and centre of mass are conserved, radii add
// by volume. Removes bodies unbound from body 0 beyond `ejection_distance` (> 0) from the
// barycentre. Returns the events; `b` is modified in place.
std::vector<Event> collide_and_eject(PointMasses& b, double t, double G, double ejection_distance);

}  // namespace orbita::nbody::detail
