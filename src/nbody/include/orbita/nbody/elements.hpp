#pragma once
// Osculating orbital elements <-> Cartesian state of a two-body orbit with gravitational parameter
// mu = G (m0 + m). Angles are in radians. Conventions (as in Murray & Dermott 1999, ch. 2):
//   a > 0 for ellipses, a < 0 for hyperbolae, a = +inf for the parabola (e = 1);
//   the mean anomaly M is n (t - tau) for ellipses, e sinh H - H for hyperbolae, and Barker's
//   D + D^3/3 with D = tan(f/2) for the parabola.
// Degenerate angles: for a circular orbit omega = 0 and f is the argument of latitude; for an
// equatorial orbit Omega = 0 and omega is the longitude of pericentre.
#include <Eigen/Geometry>  // cross products

#include "orbita/core/vec3.hpp"

namespace orbita::nbody {

struct Elements {
  double a = 0.0;      // semi-major axis (length)
  double e = 0.0;      // eccentricity
  double inc = 0.0;    // inclination [0, pi]
  double Omega = 0.0;  // longitude of the ascending node [0, 2 pi)
  double omega = 0.0;  // argument of pericentre [0, 2 pi)
  double M = 0.0;      // mean anomaly (see above)
  double f = 0.0;      // true anomaly (-pi, pi]
};

struct StateVector {
  Vec3 r = Vec3::Zero();
  Vec3 v = Vec3::Zero();
};

// Elements of the relative orbit (r, v) (body relative to the central body). Never throws for a
// state: r = 0 gives NaN elements, a radial orbit (r x v = 0) gives a, e = 1 and NaN angles.
// Throws InputError if mu <= 0.
Elements cartesian_to_elements(double mu, const Vec3& r, const Vec3& v);

// Relative position and velocity from a, e, inc, Omega, omega and the TRUE anomaly f (el.M is
// ignored). Throws InputError if the elements are inconsistent (e < 0, a <= 0 with e < 1, ...).
StateVector elements_to_cartesian(double mu, const Elements& el);

// Kepler's equation in all three conic cases; M -> f solves it by Newton's method with a
// bracketing safeguard, f -> M is closed form.
double mean_to_true_anomaly(double M, double e);
double true_to_mean_anomaly(double f, double e);

}  // namespace orbita::nbody
