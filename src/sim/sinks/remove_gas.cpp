// Removal of gas particles (accretion, sink creation).
#include "orbita/sim/sinks.hpp"

namespace orbita::sim {

void remove_gas(sph::GasState& g, const std::vector<char>& remove) {
  const std::size_t n = g.size();
  const auto arrays = g.named_arrays();
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (remove[i]) continue;
    if (k != i) {
      g.id[k] = g.id[i];
      for (const auto& [name, a] : arrays) (*a)[k] = (*a)[i];
    }
    ++k;
  }
  g.id.resize(k);
  for (const auto& [name, a] : arrays) a->resize(k);
  // The integrator's flags (all 1 between steps) and block clocks (meaningless between steps,
  // empty with global steps) only need the new length.
  g.active.assign(k, 1);
  if (!g.bin.empty()) g.bin.assign(k, 0);
  if (!g.tick_begin.empty()) g.tick_begin.assign(k, 0);
  if (!g.tick_end.empty()) g.tick_end.assign(k, 0);
}

}  // namespace orbita::sim
