#pragma once
// The Model for gas with self-gravity and/or point masses (stars, planets, sinks).
// Chosen for scenes with a [gravity] table, [[bodies]] together with gas, or a gravity setup
// ([setup] type = "evrard" | "cloud" | "disc").
#include <memory>

#include "orbita/core/config.hpp"
#include "orbita/core/units.hpp"
#include "orbita/sim/model.hpp"

namespace orbita::sim::coupling {

// True when the scene needs the coupled model rather than plain SPH.
bool wants_coupled_model(Section root);

// Reads [sph], [eos], [integrator], [external], [gravity], [sinks], [nbody], [[bodies]], [setup].
std::unique_ptr<Model> make_coupled_model(Section root, const UnitSystem& units);

}  // namespace orbita::sim::coupling
