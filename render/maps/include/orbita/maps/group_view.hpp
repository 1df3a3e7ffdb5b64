#pragma once
// Views over particle groups read back from a snapshot, in the form the interpolators and the
// VTK writers take.
#include <string>

#include "orbita/core/field.hpp"
#include "orbita/io/snapshot.hpp"

namespace orbita::maps {

// A view over a group read back from a snapshot (row-major count x components datasets). Datasets
// whose size does not match count x components, or with more than 3 components, are left out;
// `ids` is null when the group has no ids.
ParticleGroupView group_view(const io::ParticleGroup& g, const std::string& kind);

}  // namespace orbita::maps
