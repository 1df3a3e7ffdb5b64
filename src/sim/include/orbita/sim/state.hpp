#pragma once
// A checkpoint: every array a model needs to continue a run bit-identically, by name.
#include <map>
#include <span>
#include <string>
#include <vector>

namespace orbita::sim {

using State = std::map<std::string, std::vector<double>>;

// A checkpoint to write without copying the particle data: views of the model's own arrays
// (`borrowed`) beside the entries computed for it (`owned`: clocks, ids as doubles, bodies).
// Valid while the model is not stepped.
struct StateSnapshot {
  State owned;
  std::map<std::string, const std::vector<double>*> borrowed;

  // Every entry by name (an owned entry shadows a borrowed one of the same name).
  std::map<std::string, std::span<const double>> view() const;
  // A copy of every entry: the State that restore() takes.
  State materialise() const;
};

}  // namespace orbita::sim
