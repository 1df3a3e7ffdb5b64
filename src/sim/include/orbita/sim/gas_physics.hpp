#pragma once
// What a gas run is made of, as the scene chooses it: the SPH options (hydrodynamics, EOS, time
// integration) and, each optional, the operators that act on the gas besides hydrodynamics.
// make_gas_system (src/sim/gas/gas_scene.cpp) is the one place where a scene's tables select them:
//   [external]  type = "hernquist" | "nfw" | ...          external potentials, one table or
//               [[external]] several (external_config.hpp)
//   [gravity]   enabled (default true when the table exists), method, theta, softening ...
//               self-gravity of the gas through the tree or by direct summation
//   [[bodies]]  point masses with the gas, moved as [gravity] bodies says:
//               "wisdom_holman" (default: the bodies' own WH map, composed with the gas by
//               Strang splitting) or "leapfrog" (kicked and drifted with the gas's steps)
//   [sinks]     enabled: sink particles created from collapsing gas (leapfrog bodies)
//   [parallel]  balance, rebalance_threshold: how several MPI ranks share the particles
// Each struct here has the keys of its table as fields.
#include <optional>
#include <vector>

#include "orbita/core/config.hpp"
#include "orbita/gravity/mass_model.hpp"
#include "orbita/gravity/options.hpp"
#include "orbita/nbody/options.hpp"
#include "orbita/sim/sinks.hpp"
#include "orbita/sph/options.hpp"

namespace orbita::sim {

enum class GravityMethod { tree, direct };
enum class BodyMotion { leapfrog, wisdom_holman };
// Self-gravity on several MPI ranks: every rank builds the tree over every rank's particles
// (replicated: the forces of one rank to round-off, 48 B per particle of the whole run on every
// rank), or over its own particles and the locally essential sets the other ranks send it
// (essential: gravity/essential.hpp; the forces of one rank to the tree's accuracy, not to
// round-off, and memory and messages that shrink as the ranks' domains grow).
enum class RankTree { replicated, essential };

// [gravity]: self-gravity of the gas, the softening of every gravitational pair, and how the
// point masses move and accrete.
struct GravityOptions {
  bool enabled = false;  // self-gravity of the gas
  GravityMethod method = GravityMethod::tree;
  gravity::TreeOptions tree;     // theta, softening, grad_h, leaf_size, group_size; G = 1 and
                                 // the SPH density kernel as the softening kernel
  double point_softening = 0.0;  // of the point masses; a gas-point pair uses max(h_i, eps_k)
  bool gas_on_points = true;     // false: a passive disc, the bodies feel no gas
  BodyMotion bodies = BodyMotion::leapfrog;  // the scene's default is wisdom_holman with [[bodies]]
  double star_accretion_radius = 0.0;        // body 0's (0: does not accrete)
  double planet_accretion_radius = 0.0;      // every other initial body's
  double step_accuracy =
      0.025;  // eta of the collisionless particles' steps (collisionless_set.hpp)
  RankTree across_ranks = RankTree::replicated;
};

// [parallel]: how the ranks of a run under mpirun share the particles (no effect on one rank).
// Each particle weighs the evaluations it needs per longest step (its cost, counted); the keys
// are cut so that every rank holds
//   work      an equal share of that weight: results bit-identical for a fixed rank and thread
//             count, run after run (the default)
//   measured  a share in proportion to its measured speed (SPH pair interactions per second of
//             its density, force and tree phases), re-measured continually and applied when the
//             imbalance it predicts for the current shares exceeds rebalance_threshold: for
//             ranks on cores of unequal speed; the cut then depends on timings, so runs agree to
//             round-off but not bit for bit
enum class Balance { work, measured };
struct ParallelOptions {
  Balance balance = Balance::work;
  double rebalance_threshold = 0.05;  // predicted max/mean rank time - 1 that triggers a new cut
};

struct GasPhysics {
  // Hydrodynamics alone (with these options): what the test problems of SPH run.
  GasPhysics(sph::SphOptions o = {}) : sph(std::move(o)) {}  // NOLINT(google-explicit-constructor)

  sph::SphOptions sph;                    // [sph], [eos], [integrator]
  gravity::CompositeModel external;       // [external] (external_config.hpp)
  std::optional<GravityOptions> gravity;  // [gravity], when the scene has gravity or bodies
  std::optional<nbody::Options> nbody;    // [nbody], when the scene has [[bodies]]
  std::optional<SinkParams> sinks;        // [sinks], when enabled
  ParallelOptions parallel;               // [parallel]
};

}  // namespace orbita::sim
