#pragma once
// The gas picture of one snapshot for a render mode: a Map2D on the run's view (and, in grid mode,
// the 3D grid it is a slice of), with the title of its colour bar.
#include <optional>
#include <string>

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

GasMap gas_map(const io::Snapshot& s, const RenderOptions& o, const RunScan& scan,
               const ProjectedKernel& kernel);

}  // namespace orbita::render::detail
