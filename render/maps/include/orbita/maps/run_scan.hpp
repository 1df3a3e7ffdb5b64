#pragma once
// First pass over a run: what every frame shares (extent, slice depth, kernel, whether there is
// gas), so that all frames of a movie use one view.
#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "orbita/core/units.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/kernels/kind.hpp"
#include "orbita/maps/axis.hpp"
#include "orbita/maps/extent.hpp"
#include "orbita/maps/field_names.hpp"
#include "orbita/maps/periodic.hpp"

namespace orbita::maps {

struct RunScan {
  std::vector<std::filesystem::path> snapshots;  // the readable ones, in index order
  std::vector<std::string> labels;               // "0003" from snapshot_0003.h5
  std::vector<double> times;
  UnitSystem units;  // of the first snapshot (a run has one unit system)
  bool has_gas = false;
  Extent extent;  // image plane, square, padded
  double w0 = 0;  // slice depth: gas centre of mass along the line of sight (first snapshot)
  kernels::KernelKind kernel = kernels::KernelKind::cubic;
  std::array<double, 2> depth{0, 0};  // line-of-sight range of the gas (for 3D grids)
  // Periodic box (u, v, w) of the first gas snapshot, if any: maps add the particles' periodic
  // images, and a box periodic and square in the image plane is the view itself.
  std::optional<PeriodicBox> box;
  std::vector<FieldEntry> gas_fields;  // of the first gas snapshot
};

// Told of each snapshot that cannot be read or drawn (maps::snapshot_damage), with the reason.
using DamageReport =
    std::function<void(const std::filesystem::path& snapshot, const std::string& reason)>;

// Reads every snapshot once (positions only matter) and the orbit rows. The view is a square
// holding the 0.5 %..99.5 % quantiles of the gas positions, the point masses and the orbits,
// padded by 10 %; for a periodic box square in the image plane, exactly that face. A snapshot
// that cannot be read or drawn is left out of the scan and passed to `damaged` (without it:
// FileError naming the snapshot and the reason).
RunScan scan_run(const std::vector<std::filesystem::path>& snapshots, const io::Timeseries& ts,
                 Axis axis, const DamageReport& damaged = {});

// The kernel named by a snapshot's "sph.kernel" parameter (a TOML string literal); cubic when the
// run has none (pure N-body).
kernels::KernelKind snapshot_kernel(const io::Snapshot& s);

}  // namespace orbita::maps
