#pragma once
// Self-consistent isotropic Hernquist (1990) and Plummer (1911) spheres of collisionless (dark
// matter) particles, velocities from the Eddington inversion of their own density in their own
// potential (eddington.hpp).
#include <cstdint>

#include "orbita/core/collisionless.hpp"
#include "orbita/gravity/mass_model.hpp"

namespace orbita::galaxy {

enum class SphereProfile { hernquist, plummer };

struct SphereParams {
  SphereProfile profile = SphereProfile::hernquist;
  double mass = 1.0;  // of the untruncated model; the particles carry M(<truncation)
  double scale = 1.0;
  // Positions are drawn inside truncation * scale. Hernquist: M(<100 a) = 0.980 M; Plummer:
  // M(<20 a) = 0.996 M.
  double truncation = 100.0;
  std::size_t n_particles = 10000;
  double softening = 0.01;  // eps (kernel h) of every particle
  std::uint64_t seed = 1;
};

// The model's gravity::MassModel (HernquistModel or PlummerModel).
gravity::MassModel sphere_model(const SphereParams& p);

// The particles in the centre-of-mass frame, ids 0..n-1.
CollisionlessParticles make_sphere(const SphereParams& p);

}  // namespace orbita::galaxy
