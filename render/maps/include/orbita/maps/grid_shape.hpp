#pragma once
// The 3D grid of a grid or volume frame: its cells, and whether the machine can hold it.
#include <cstddef>

#include "orbita/maps/grid3d.hpp"
#include "orbita/maps/options.hpp"
#include "orbita/maps/run_scan.hpp"

namespace orbita::maps {

// Automatic grid sides (MapOptions::grid_side = 0): grid mode min(resolution, 256), volume 128.
inline constexpr int kAutoGridSide = 256, kAutoVolumeSide = 128;

// Cells of the 3D grid of a grid/volume frame: side n over the image plane, nz over the gas depth
// (cubic cells), centred on the slice depth w0.
Grid3D grid_shape(const MapOptions& o, const RunScan& scan);

// Bytes grid_map needs for `cells` cells: 8 per cell for the result and for each thread's
// buffer, twice with Shepard normalisation. Throws InputError naming --grid-side when that is
// more than `limit` bytes (default: half of the physical memory).
std::size_t check_grid_memory(std::size_t cells, bool shepard, int threads, std::size_t limit = 0);

}  // namespace orbita::maps
