#pragma once
// The gas's active flags as the gravity solvers take them.
#include <cstdint>

#include "orbita/sph/gas_state.hpp"

namespace orbita::sim {

// gas.active, or nullptr when every particle is active (global steps).
inline const std::uint8_t* active_mask(const sph::GasState& gas) {
  if (gas.active.size() != gas.size()) return nullptr;
  for (const std::uint8_t a : gas.active)
    if (!a) return gas.active.data();
  return nullptr;
}

}  // namespace orbita::sim
