#pragma once
// Whether a file setup may continue from its Orbita snapshot's checkpoint: "the same physics".
//
// The same physics means: every resolved key of the tables that choose the physics, [sph], [eos],
// [integrator], [external], [gravity], [nbody], [sinks] and [[bodies]], has the same value (as
// TOML text) in the run's scene and in the original run's (the snapshot's /Parameters), a key
// present in one only counting as a difference; a [gravity] table whose `enabled` is false (or
// absent) counts as absent when neither run has point masses, and so does a [sinks] table whose
// `enabled` is false; and the original's setup did not set part of the physics itself (the cloud's
// sound speed, the disc's EOS: setups "cloud" and "disc"). The run's units must also equal the
// file's (read_file_setup drops the checkpoint otherwise).
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orbita::sim {

// The first difference, described ("sph.eta: 1.2 here, 1.3 in the original"); nullopt when none.
std::optional<std::string> physics_difference(
    const std::vector<std::pair<std::string, std::string>>& run,
    const std::map<std::string, std::string>& original, bool has_points);

}  // namespace orbita::sim
