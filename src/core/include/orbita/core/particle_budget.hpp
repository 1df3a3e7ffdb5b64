#pragma once
// The particle count a setup may ask for: `n_particles` read from a section and checked against
// this machine's physical memory, so a count whose run cannot fit is refused at the key (in
// `orbita check` too) instead of failing in an allocation minutes later.
#include <cstdint>

#include "orbita/core/config.hpp"

namespace orbita {

// Physical memory of this machine in bytes; 0 where the system does not say.
double physical_memory_bytes();
// This process's resident memory now, and its peak so far (getrusage), in bytes; 0 where the
// system does not say.
double resident_bytes();
double peak_resident_bytes();

struct ParticleBudget {
  double at_least = 1;                 // smallest count the setup accepts
  double peak_bytes_per_particle = 0;  // measured peak resident bytes per particle of a run
};

// Reads `n_particles` (fallback when absent); a count needing more than the physical memory is
// reported at the key and the fallback is returned, so reading can go on.
std::int64_t particle_count(Section& s, std::int64_t fallback, const ParticleBudget& b);

}  // namespace orbita
