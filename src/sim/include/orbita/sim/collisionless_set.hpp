#pragma once
// The gas driver's collisionless particles (dark matter and stars in one array, so that one tree
// holds them with the gas) and their leapfrog state: kick-drift-kick with individual
// power-of-two steps on the gas's block clock (gas_system.hpp), each particle's step from the
// acceleration criterion of GADGET-2 (Springel 2005, MNRAS 364, 1105, eq. 34):
//   dt_i = sqrt(2 eta eps_i / |a_i|),   eta = [gravity] step_accuracy (0.025).
// Velocities are kicked in place: between the opening and the closing half kick of a particle's
// step they are its mid-step velocities, which the drifts use; at a block end every particle is
// synchronised.
#include <cstdint>
#include <vector>

#include "orbita/core/collisionless.hpp"

namespace orbita::sim {

struct CollisionlessSet {
  CollisionlessParticles p;        // dark matter first, then stars
  std::vector<std::uint8_t> star;  // 1: a star (PartType4), 0: dark matter (PartType1)
  std::vector<std::uint8_t> active, bin;
  std::vector<std::uint64_t> tick_begin, tick_end;
  std::vector<double> dt_stable;
  double step_accuracy = 0.025;

  static CollisionlessSet from(const CollisionlessParticles& dark_matter,
                               const CollisionlessParticles& stars, double step_accuracy);
  std::size_t size() const { return p.size(); }
  bool empty() const { return p.size() == 0; }
  // A copy of the particles of one type.
  CollisionlessParticles of(CollisionlessType t) const;

  void zero_active_accelerations();
  // dt_stable of the active particles from their accelerations.
  void update_steps();
  void kick(std::size_t i, double dt);
  void drift_all(double dt);
  double min_step() const;
  double max_step() const;
};

}  // namespace orbita::sim
