#pragma once
// The simulation box of a snapshot, for periodic images in maps (orbita/maps/periodic.hpp).
#include <optional>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/axis.hpp"
#include "orbita/maps/periodic.hpp"

namespace orbita::maps::detail {

// The periodic box of the run in (u, v, w) of `axis`, from the domain the snapshot records in
// /Header (BoxLo, BoxHi, Periodic: io::Snapshot::domain); nullopt for open boundaries, and for
// runs with point masses (their coupled model needs open boxes).
std::optional<PeriodicBox> snapshot_box(const io::Snapshot& s, Axis axis);

}  // namespace orbita::maps::detail
