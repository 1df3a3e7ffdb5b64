#pragma once
// The Kepler drift: exact two-body propagation in universal variables (Danby 1992, "Fundamentals
// of Celestial Mechanics", ch. 6.9; Stumpff functions; Wisdom & Hernandez 2015 for the f and g
// form). Valid for ellipses, parabolae and hyperbolae, forward and backward in time.
#include "orbita/core/errors.hpp"
#include "orbita/core/vec3.hpp"

namespace orbita::nbody {

// Stumpff functions c_k(z) = sum_j (-z)^j / (k + 2j)!  for k = 0..3.
struct Stumpff {
  double c0, c1, c2, c3;
};
Stumpff stumpff(double z);

// Lagrange coefficients of a drift: r = f r0 + g v0, v = fdot r0 + gdot v0.
struct FG {
  double f, g, fdot, gdot;
};

// The f and g coefficients of the orbit (r0, v0) about mu after time dt. Throws RunError if the
// universal Kepler equation cannot be solved (non-finite input).
FG kepler_fg(double mu, const Vec3& r0, const Vec3& v0, double dt);

// Replaces (r, v) by the two-body state a time dt later.
void kepler_drift(double mu, Vec3& r, Vec3& v, double dt);

}  // namespace orbita::nbody
