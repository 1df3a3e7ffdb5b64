#pragma once
// The domain decomposition: particles in Morton-key order (morton.hpp) cut into one range of
// keys per rank, balanced by particle count over 2^16 key buckets (the ranges move with the
// particles at every evaluation, so they are a function of the positions alone, and a restart
// meets the same ranges).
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

// The rank owning each particle of s.
std::vector<int> owners(const sph::GasState& s, const MortonFrame& f, const par::Comm& comm,
                        bool replicated);

}  // namespace orbita::sim::dist
