#pragma once
// The gas picture of one snapshot for a render mode: a Map2D on the run's view (and, in grid mode,
// the 3D grid it is a slice of), with the title of its colour bar.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "orbita/io/snapshot.hpp"
#include "orbita/render/grid.hpp"
#include "orbita/render/image.hpp"
#include "orbita/render/options.hpp"
#include "orbita/render/projected_kernel.hpp"
#include "run_scan.hpp"

namespace orbita::render::detail {

struct GasMap {
  Map2D map;
  std::optional<Grid3D> grid;  // grid mode only
  std::string title;           // "Column density [M L^-2]"
};

// Automatic grid sides (RenderOptions::grid_side = 0): grid mode min(resolution, 256), volume 128.
inline constexpr int kAutoGridSide = 256, kAutoVolumeSide = 128;

// Cells of the 3D grid of a grid/volume frame: side n over the image plane, nz over the gas depth
// (cubic cells), centred on the slice depth w0.
Grid3D grid_shape(const RenderOptions& o, const RunScan& scan);

// Bytes grid_map needs for `cells` cells: 8 per cell for the result and for each thread's
// buffer, twice with Shepard normalisation. Throws InputError naming --grid-side when that is
// more than `limit` bytes (default: half of the physical memory).
std::size_t check_grid_memory(std::size_t cells, bool shepard, int threads, std::size_t limit = 0);

// "Pressure [M L^-1 T^-2]": the field and its code-unit dimension.
std::string field_title(const io::Snapshot& s, const RenderOptions& o);

// Per-particle values of the field for 3D views (Density itself, or the gathered field).
std::vector<double> particle_values(const io::Snapshot& s, const RenderOptions& o,
                                    std::vector<std::array<double, 3>>& uvw);

// The gas sample of a snapshot for mapping, with the periodic images (periodic.hpp) of a
// periodic box (none along the line of sight for column projections).
SphSample gas_sample(const io::Snapshot& s, const RenderOptions& o, const RunScan& scan,
                     double support_radius);

GasMap gas_map(const io::Snapshot& s, const RenderOptions& o, const RunScan& scan,
               const ProjectedKernel& kernel);

}  // namespace orbita::render::detail
