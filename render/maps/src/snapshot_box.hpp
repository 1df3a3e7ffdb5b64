#pragma once
// The simulation box of a snapshot, for periodic images in maps (orbita/maps/periodic.hpp).
#include <optional>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/axis.hpp"
#include "orbita/maps/periodic.hpp"

namespace orbita::maps::detail {

// The periodic box of the run in (u, v, w) of `axis`, or nullopt for open boundaries.
// Snapshots record the domain in /Header (BoxLo, BoxHi, Periodic: io::Snapshot::domain). Older
// snapshots without it: reconstructed from the resolved scene the snapshot carries, the way the
// SPH setups build it (src/sph/setups): "uniform" and "sedov" use setup.box_lo/box_hi (default
// [-0.5, 0.5]^3), periodic on their setup.dim axes; the 3D "sod" tube is [-1, 1] x [0, w]^2 with
// w = setup.width. Other setups and runs with point masses or self-gravity are open.
std::optional<PeriodicBox> snapshot_box(const io::Snapshot& s, Axis axis);

}  // namespace orbita::maps::detail
