// StateSnapshot: a checkpoint as views of a model's arrays plus the entries made for it.
#include "orbita/sim/state.hpp"

namespace orbita::sim {

std::map<std::string, std::span<const double>> StateSnapshot::view() const {
  std::map<std::string, std::span<const double>> v;
  for (const auto& [name, a] : borrowed) v[name] = std::span<const double>(*a);
  for (const auto& [name, a] : owned) v[name] = std::span<const double>(a);
  return v;
}

State StateSnapshot::materialise() const {
  State st;
  for (const auto& [name, a] : view()) st[name].assign(a.begin(), a.end());
  return st;
}

}  // namespace orbita::sim
