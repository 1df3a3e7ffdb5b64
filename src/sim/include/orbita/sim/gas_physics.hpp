#pragma once
// What a gas run is made of, as the scene chooses it: the SPH options (hydrodynamics, EOS, time
// integration) and, each optional, the operators that act on the gas besides hydrodynamics.
// read_gas_physics() is the one place where a scene's tables select them:
//   [external]  type = "point_mass" | "harmonic"       an external potential
//   [gravity]   enabled (default true when the table exists), method, theta, softening ...
//               self-gravity of the gas through the tree or by direct summation
//   [[bodies]]  point masses with the gas, moved as [gravity] bodies says:
//               "wisdom_holman" (default: the bodies' own WH map, composed with the gas by
//               Strang splitting) or "leapfrog" (kicked and drifted with the gas's steps)
//   [sinks]     enabled: sink particles created from collapsing gas (leapfrog bodies)
#include <optional>
#include <vector>

#include "orbita/core/config.hpp"
#include "orbita/gravity/external.hpp"
#include "orbita/gravity/options.hpp"
#include "orbita/nbody/options.hpp"
#include "orbita/sim/sinks.hpp"
#include "orbita/sph/options.hpp"

namespace orbita::sim {

enum class GravityMethod { tree, direct };

// [gravity]: self-gravity of the gas, and the softening of every gravitational pair.
struct GravityOptions {
  bool self_gravity = false;
  GravityMethod method = GravityMethod::tree;
  gravity::TreeOptions tree;     // G = 1, the SPH density kernel as the softening kernel
  double point_softening = 0.0;  // of the point masses; a gas-point pair uses max(h_i, eps_k)
};

enum class BodyMotion { leapfrog, wisdom_holman };

// [[bodies]] with gas, and how they move.
struct BodyOptions {
  BodyMotion motion = BodyMotion::wisdom_holman;
  nbody::Options nbody;                  // wisdom_holman: integrator wh, splitting dkd, dt
  std::vector<double> accretion_radius;  // per initial body (0: does not accrete)
  bool gas_on_bodies = true;             // false: a passive disc, the bodies feel no gas
};

struct GasPhysics {
  // Hydrodynamics alone (with these options): what the test problems of SPH run.
  GasPhysics(sph::SphOptions o = {}) : sph(std::move(o)) {}  // NOLINT(google-explicit-constructor)

  sph::SphOptions sph;
  gravity::ExternalPotential external;
  GravityOptions gravity;
  std::optional<BodyOptions> bodies;
  std::optional<SinkParams> sinks;
};

// Reads [sph], [eos], [integrator], [external], and [gravity], [nbody], [sinks] when the scene has
// self-gravity, bodies or sinks (or a self-gravitating setup: evrard, cloud, disc).
GasPhysics read_gas_physics(Section root, bool has_bodies, bool gravity_setup);

}  // namespace orbita::sim
