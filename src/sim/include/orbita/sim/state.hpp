#pragma once
// A checkpoint: every array a model needs to continue a run bit-identically, by name.
#include <map>
#include <string>
#include <vector>

#include "orbita/io/checkpoint.hpp"

namespace orbita::sim {

using State = std::map<std::string, std::vector<double>>;

// A checkpoint to write without copying the particle data: views of the model's own arrays, or
// values made block by block when written (`borrowed`: io::CheckpointArray), beside the entries
// computed for it (`owned`: clocks, bodies). Valid while the model is not stepped.
struct StateSnapshot {
  State owned;
  std::map<std::string, io::CheckpointArray> borrowed;

  // Every entry by name (an owned entry shadows a borrowed one of the same name).
  io::CheckpointView view() const;
  // A copy of every entry: the State that restore() takes.
  State materialise() const;
};

}  // namespace orbita::sim
