#include "orbita/maps/grid_shape.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orbita/core/errors.hpp"

namespace orbita::maps {

Grid3D grid_shape(const MapOptions& o, const RunScan& scan) {
  const int n = o.grid_side > 0          ? o.grid_side
                : o.mode == Mode::volume ? kAutoVolumeSide
                                         : std::min(o.resolution, kAutoGridSide);
  // Centred on the slice depth w0 (its middle layer is the grid-mode picture), deep enough for
  // the gas depth range on both sides.
  const double width = scan.extent.x1 - scan.extent.x0,
               depth = 2 * std::max(scan.depth[1] - scan.w0, scan.w0 - scan.depth[0]);
  const int nz = std::clamp(int(std::lround(n * depth / width)), 1, n);
  Grid3D g;
  g.n = {n, n, nz};
  g.lo = {scan.extent.x0, scan.extent.y0, scan.w0 - 0.5 * nz * width / n};
  g.hi = {scan.extent.x1, scan.extent.y1, scan.w0 + 0.5 * nz * width / n};
  return g;
}

std::size_t check_grid_memory(std::size_t cells, bool shepard, int threads, std::size_t limit) {
  if (limit == 0) {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    limit =
        pages > 0 && page > 0 ? std::size_t(pages) * std::size_t(page) / 2 : std::size_t(1) << 32;
  }
  const double buffers = double(threads + 1) * (shepard ? 2 : 1);
  const double bytes = 8.0 * double(cells) * buffers;
  if (bytes > double(limit)) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "render: the 3D grid (%.3g cells, %.0f buffers of 8 bytes per cell) needs "
                  "%.3g GiB, more than the %.3g GiB allowed (half the memory): lower --grid-side",
                  double(cells), buffers, bytes / double(1 << 30), double(limit) / double(1 << 30));
    throw InputError(msg);
  }
  return std::size_t(bytes);
}

}  // namespace orbita::maps
