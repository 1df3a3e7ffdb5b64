#pragma once
// The lecture's comparisons for a scene that `orbita compare` is given without --vary: one-key
// variations of the base scene (a listed set, not a product), each compared with one other row.
//   gas:    integrator.type euler | leapfrog; sph.force lecture | symmetric;
//           sph.h_mode global | evolved | adaptive; sph.kernel gaussian | cubic | wendland_c4
//   N-body: fixed-step WH through the encounters vs the hybrid (switch at 3 Hill radii);
//           Jacobi vs democratic heliocentric WH; no corrector vs corrector 11; WH vs IAS15.
// The values the base scene already has are its own row ("base"), not a second run.
#include <string>
#include <utility>
#include <vector>

#include "orbita/compare/variants.hpp"

namespace orbita::compare {

enum class SceneKind { gas, nbody };

using Resolved = std::vector<std::pair<std::string, std::string>>;  // Config::resolved_flat()

// Gas when the resolved scene has [sph] keys, else N-body.
SceneKind scene_kind(const Resolved& base);

// The base row first, then the variants. N-body variants set the keys their integrator needs
// and remove those it refuses (e.g. nbody.encounter_hill_radii for WH).
std::vector<Variant> default_variants(SceneKind kind, const Resolved& base);

// A resolved value without its TOML quotes: "\"cubic\"" -> "cubic".
std::string plain_value(const Resolved& r, const std::string& key);

}  // namespace orbita::compare
