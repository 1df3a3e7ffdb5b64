#pragma once
// A checkpoint: every array a model needs to continue a run bit-identically, by name.
#include <map>
#include <string>
#include <vector>

namespace orbita::sim {

using State = std::map<std::string, std::vector<double>>;

}  // namespace orbita::sim
