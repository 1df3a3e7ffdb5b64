#include "by_id.hpp"

#include <algorithm>

namespace orbita::sim {

namespace {
// Dense storage up to this many slots per particle (plus a floor): beyond it the ids are sparse.
constexpr std::uint64_t kSlotsPerParticle = 8, kMinSlots = 4096;
}  // namespace

void ById::scatter(const std::vector<std::uint64_t>& id, const std::vector<double>& v) {
  const std::uint64_t top = id.empty() ? 0 : *std::max_element(id.begin(), id.end());
  if (top >= kSlotsPerParticle * id.size() + kMinSlots) return clear();
  if (value_.size() <= top) value_.resize(top + 1, 0.0), has_.resize(top + 1, 0);
  std::fill(has_.begin(), has_.end(), 0);
  for (std::size_t k = 0; k < id.size(); ++k) value_[id[k]] = v[k], has_[id[k]] = 1;
}

bool ById::gather(const std::vector<std::uint64_t>& id, std::vector<double>& out) const {
  out.resize(id.size());
  for (std::size_t k = 0; k < id.size(); ++k) {
    if (id[k] >= has_.size() || !has_[id[k]]) return false;
    out[k] = value_[id[k]];
  }
  return true;
}

}  // namespace orbita::sim
