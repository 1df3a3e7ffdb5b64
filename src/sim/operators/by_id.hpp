#pragma once
// Per-particle values that must outlive the gas's re-ordering: the SPH neighbour tree permutes
// the gas arrays at every density pass, so values kept outside sph::GasState (here the grad-h
// factor zeta/Omega of the particles not re-evaluated in a substep) are stored by particle id.
// Dense by id (ids are 0..N-1 from the setups, minus accreted ones); ids far beyond the particle
// count make the store refuse, and the caller then recomputes every particle instead.
#include <cstdint>
#include <vector>

namespace orbita::sim {

class ById {
 public:
  // Stores v[k] under id[k] for every k (replacing what was there).
  void scatter(const std::vector<std::uint64_t>& id, const std::vector<double>& v);
  // out[k] = the value stored under id[k]; false (out unspecified) if any id has none.
  bool gather(const std::vector<std::uint64_t>& id, std::vector<double>& out) const;
  void clear() { value_.clear(), has_.clear(); }

 private:
  std::vector<double> value_;
  std::vector<std::uint8_t> has_;
};

}  // namespace orbita::sim
