#pragma once
// The domain decomposition: particles in Morton-key order (morton.hpp) cut into one range of
// keys per rank, balanced over 2^16 key buckets by particle count, or with individual time
// steps by cost: a particle weighs the evaluations it needs per longest step, 2^k for a step
// 2^k times shorter than the longest (integers, so the sums are exact in any order). The ranges
// are recomputed at every evaluation from the state alone (positions, dt_stable), so a restart
// meets the same ranges.
#include <vector>

#include "morton.hpp"
#include "orbita/core/comm.hpp"
#include "orbita/sph/box.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim::dist {

// Periodic axes span the box; open axes the particles' extent: over every rank's particles, or
// over s alone when `replicated` (every rank holds the same particles, as set-ups make them).
MortonFrame morton_frame(const sph::GasState& s, const sph::Box& box, int dim,
                         const par::Comm& comm, bool replicated);

// The rank owning each particle of s; `by_cost`: weighted by the steps (above). `shares`: each
// rank's fraction of the weight (balance.hpp; empty: equal shares).
std::vector<int> owners(const sph::GasState& s, const MortonFrame& f, const par::Comm& comm,
                        bool replicated, bool by_cost = false,
                        const std::vector<double>& shares = {});

}  // namespace orbita::sim::dist
