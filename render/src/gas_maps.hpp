#pragma once
// The gas picture of one snapshot for a render mode: a Map2D on the run's view (and, in grid mode,
// the 3D grid it is a slice of), with the title of its colour bar.
#include <optional>
#include <array>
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

// Largest 3D grid side (memory: 8 bytes x n^3 per thread).
inline constexpr int kMaxGridSide = 256;

// "Pressure [M L^-1 T^-2]": the field and its code-unit dimension.
std::string field_title(const io::Snapshot& s, const RenderOptions& o);

// Per-particle values of the field for 3D views (Density itself, or the gathered field).
std::vector<double> particle_values(const io::Snapshot& s, const RenderOptions& o,
                                    std::vector<std::array<double, 3>>& uvw);

GasMap gas_map(const io::Snapshot& s, const RenderOptions& o, const RunScan& scan,
               const ProjectedKernel& kernel);

}  // namespace orbita::render::detail
