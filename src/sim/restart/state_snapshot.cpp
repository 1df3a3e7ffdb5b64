// StateSnapshot: a checkpoint as views of a model's arrays plus the entries made for it.
#include "orbita/sim/state.hpp"

namespace orbita::sim {

io::CheckpointView StateSnapshot::view() const {
  io::CheckpointView v = borrowed;
  for (const auto& [name, a] : owned) v[name] = std::span<const double>(a);
  return v;
}

State StateSnapshot::materialise() const {
  State st;
  for (const auto& [name, a] : view()) st[name] = a.materialise();
  return st;
}

}  // namespace orbita::sim
