#pragma once
// The names a user may give `orbita render --field`: a gas dataset's own name in any case
// ("density", "DENSITY"; '_', '-' and spaces ignored), or a SPLASH-style alias:
//   rho, dens -> Density            u, utherm -> InternalEnergy     h, hsml -> SmoothingLength
//   P, pr, pres -> Pressure         v, vel, velocity -> Velocities  m, mass -> Masses
//   pos, position, r -> Coordinates a, acc, accel -> Acceleration
// A vector field takes a component suffix ".x", ".y", ".z" or ".norm" ("vel.x", "v.norm"), and
// vx, vy, vz, ax, ay, az, x, y, z and speed (|v|) name components directly.
#include <string>
#include <utility>
#include <vector>

#include "orbita/core/field.hpp"

namespace orbita::maps {

// A field a snapshot's gas holds: dataset name and components (1 or 3).
struct FieldEntry {
  std::string name;
  int components = 1;
};

// The aliases of the standard gas fields, (alias, dataset name), in the order above.
const std::vector<std::pair<std::string, std::string>>& field_aliases();

// The dataset name (with component suffix) `requested` stands for among the standard gas fields,
// without looking at a snapshot: "rho" -> "Density", "vx" -> "Velocities.x", "pressure" ->
// "Pressure". A name it does not know is returned unchanged.
std::string canonical_field(const std::string& requested);

// The field `requested` names among the fields `gas` holds: "Name" for a scalar, "Name.x|y|z|norm"
// for a vector. Throws InputError for a vector without a component, a scalar with one, or a
// name that matches nothing: the message lists the available names and their aliases and
// suggests the closest ("did you mean 'Density'?").
std::string resolve_field(const std::vector<FieldEntry>& gas, const std::string& requested);
std::vector<FieldEntry> field_entries(const ParticleGroupView& gas);

}  // namespace orbita::maps
