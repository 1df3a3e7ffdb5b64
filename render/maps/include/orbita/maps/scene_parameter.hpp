#pragma once
// Values of the resolved scene stored in a snapshot (io::Snapshot::parameters: every key of the
// scene, defaults filled in, as TOML literals).
#include <string>

#include "orbita/io/snapshot.hpp"

namespace orbita::maps {

// The number at `key`. Throws InputError when it is missing or not a number.
double number_parameter(const io::Snapshot& s, const std::string& key);

// setup.type without its quotes ("sod", "sedov", ...); empty when the scene has none.
std::string setup_type(const io::Snapshot& s);

}  // namespace orbita::maps
