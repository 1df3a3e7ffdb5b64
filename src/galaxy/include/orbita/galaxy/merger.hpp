#pragma once
// Two disc galaxies on a parabolic Keplerian orbit of their centres (Toomre & Toomre 1972; the
// GADGET-2 merger examples, Springel 2005): pericentre distance r_p, initial separation r_0.
#include "orbita/core/vec3.hpp"
#include "orbita/galaxy/disc_galaxy.hpp"

namespace orbita::galaxy {

struct MergerParams {
  DiscGalaxyParams galaxy;  // the first; the second is it scaled by mass_ratio
  double mass_ratio = 1.0;  // M_2 / M_1 (0 < q <= 1 typically)
  double pericentre = 10.0, separation = 100.0;
  // Orientation of each disc's spin: inclination i to the orbital angular momentum (the z axis)
  // and argument omega; radians in the struct (the scene keys are in degrees).
  double inclination_1 = 0.0, omega_1 = 0.0, inclination_2 = 0.0, omega_2 = 0.0;
};

// Galaxy 2: masses times q, lengths and softenings times q^(1/3), u times q^(2/3) (the virial
// scaling at fixed density, velocities times q^(1/3)); seed + 100.
DiscGalaxyParams scaled_galaxy(const DiscGalaxyParams& p, double q);

// Relative position and velocity (r_2 - r_1, v_2 - v_1) of two point masses of total mass M on a
// parabola (e = 1) of pericentre r_p, at separation r_0 >= r_p before pericentre, in the x-y plane
// with the angular momentum along +z and the pericentre on the +x axis: with p = 2 r_p,
//   r = p / (1 + cos f),  cos f = p/r_0 - 1, f < 0,
//   v_r = sqrt(M/p) sin f,  v_t = sqrt(M/p) (1 + cos f)   (Murray & Dermott 1999, eqs. 2.31-2.32).
struct RelativeOrbit {
  Vec3 x, v;
};
RelativeOrbit parabolic_orbit(double M, double r_p, double r_0);

// Pericentre of the Kepler orbit with relative position x and velocity v of total mass M:
// q = h^2 / (M (1 + e)), e from the Laplace-Runge-Lenz vector.
double kepler_pericentre(double M, const Vec3& x, const Vec3& v);

// The rotation taking the disc's z axis to its spin: R_z(omega) R_x(inclination).
Eigen::Matrix3d disc_orientation(double inclination, double omega);

// n_particles of `p.galaxy` is the total of both galaxies, split in proportion to the masses
// (1 : q, equal particle masses). Both galaxies need a live halo. Centre-of-mass frame, ids
// 0..N-1 (gas of both, dark matter of both, stars of both).
GalaxySetup make_merger(const MergerParams& p, sph::SphOptions& o);

}  // namespace orbita::galaxy
