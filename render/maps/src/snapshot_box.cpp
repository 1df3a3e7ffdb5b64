#include "snapshot_box.hpp"

namespace orbita::maps::detail {

std::optional<PeriodicBox> snapshot_box(const io::Snapshot& s, Axis axis) {
  if (!s.domain.any_periodic()) return std::nullopt;
  if (s.points.count > 0) return std::nullopt;  // bodies need open boxes (coupled model)
  const PlaneAxes ax = plane_axes(axis);
  const int order[3] = {ax.u, ax.v, ax.w};
  PeriodicBox b;
  for (int d = 0; d < 3; ++d)
    b.lo[d] = s.domain.lo[order[d]], b.hi[d] = s.domain.hi[order[d]],
    b.periodic[d] = s.domain.periodic[order[d]];
  return b;
}

}  // namespace orbita::maps::detail
