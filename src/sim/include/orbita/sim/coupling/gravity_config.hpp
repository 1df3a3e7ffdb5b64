#pragma once
// The scene's [gravity] table: self-gravity of the gas and the gas <-> point-mass coupling.
//   enabled          = true            self-gravity between gas particles
//   method           = "tree" | "direct"   Barnes-Hut octree (orbita/gravity/tree.hpp) or the
//                                      O(N^2) reference
//   theta, softening, grad_h, leaf_size, group_size   as in gravity::read_tree_options
//   point_softening  = 0.0             softening length of the point masses (stars, planets);
//                                      a gas-point pair is softened by max(h_i, eps_k)
// G is 1 (code units) and the softening kernel is the SPH density kernel, so gravity and
// hydrodynamics cannot disagree (Price & Monaghan 2007).
#include "orbita/core/config.hpp"
#include "orbita/gravity/options.hpp"
#include "orbita/sph/options.hpp"

namespace orbita::sim::coupling {

enum class GravityMethod { tree, direct };

struct GravityConfig {
  bool enabled = false;
  GravityMethod method = GravityMethod::tree;
  gravity::TreeOptions tree;
  double point_softening = 0.0;
};

// Reads [gravity] (absent table: self-gravity off). The kernel is taken from the SPH options.
GravityConfig read_gravity_config(Section root, const sph::SphOptions& o);

}  // namespace orbita::sim::coupling
