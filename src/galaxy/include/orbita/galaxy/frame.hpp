#pragma once
// Whole-system operations on initial conditions: the centre-of-mass frame, rigid motions, ids.
#include "orbita/core/vec3.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::galaxy {

// Total mass, centre of mass and mean velocity of every particle (gas, dark matter, stars).
struct Moments {
  double mass = 0;
  Vec3 centre = Vec3::Zero(), velocity = Vec3::Zero();
};
Moments moments(const sph::InitialConditions& ic);
Moments moments(const CollisionlessParticles& p);

// Subtracts the centre of mass and the mean velocity: zero total momentum, centre at the origin.
void to_centre_of_mass_frame(sph::InitialConditions& ic);
void to_centre_of_mass_frame(CollisionlessParticles& p);

// x -> R x + dx, v -> R v + dv for every particle.
void move(sph::InitialConditions& ic, const Eigen::Matrix3d& R, const Vec3& dx, const Vec3& dv);

// Ids 0..N-1 over all particles, one counter: gas first, then dark matter, then stars.
void number_particles(sph::InitialConditions& ic);

// Appends every particle of `b` to `a` (ids kept; renumber afterwards).
void append(sph::InitialConditions& a, const sph::InitialConditions& b);

}  // namespace orbita::galaxy
