#pragma once
// The [run] and [output] tables of a scene (read by load_scene).
#include <string>
#include <string_view>

#include "orbita/core/config.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::sim {

RunOptions read_run(Section root);
OutputOptions read_output(Section root, const std::string& scene_name, double t_end);

// A wall-clock duration "90s", "30min", "1.5h" in seconds; "off" is 0. Anything else throws
// ConfigError naming `key` of `table`.
double parse_wall_duration(const Section& table, std::string_view key, const std::string& text);

}  // namespace orbita::sim
