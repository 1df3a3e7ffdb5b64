#pragma once
// The gas picture of one snapshot for a map mode: a Map2D on the run's view (and, in grid and
// volume modes, the 3D grid it is a slice of), with the title of its colour bar.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/grid3d.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/options.hpp"
#include "orbita/maps/projected_kernel.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/maps/sample.hpp"

namespace orbita::maps {

struct GasMap {
  Map2D map;
  std::optional<Grid3D> grid;  // grid and volume modes only
  std::string title;           // "Column density [M L^-2]"
};

// "Pressure [M L^-1 T^-2]": the field and its code-unit dimension.
std::string field_title(const io::Snapshot& s, const MapOptions& o);

// Per-particle values of the field for 3D views (Density itself, or the gathered field), and
// their positions (u, v, w) in `uvw`.
std::vector<double> particle_values(const io::Snapshot& s, const MapOptions& o,
                                    std::vector<std::array<double, 3>>& uvw);

// The gas sample of a snapshot for mapping, with the periodic images (periodic.hpp) of a
// periodic box (none along the line of sight for column projections).
SphSample gas_sample(const io::Snapshot& s, const MapOptions& o, const RunScan& scan,
                     double support_radius);

// The map of mode o.mode (slice, column, grid or volume; InputError for the others) on the run's
// view, pixels and cells outside a periodic box cleared.
GasMap gas_map(const io::Snapshot& s, const MapOptions& o, const RunScan& scan,
               const ProjectedKernel& kernel);

}  // namespace orbita::maps
