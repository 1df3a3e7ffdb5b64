#pragma once
// The simulation domain: per-axis bounds and periodicity. Open axes ignore the bounds.
#include <array>

namespace orbita::sph {

struct Box {
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};

  double length(int a) const { return hi[a] - lo[a]; }
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  // Maps a coordinate back into [lo, hi) on a periodic axis (no-op on open axes).
  double wrap(int a, double x) const {
    if (!periodic[a]) return x;
    const double L = length(a);
    while (x >= hi[a]) x -= L;
    while (x < lo[a]) x += L;
    return x;
  }
  // Minimum-image separation on axis a.
  double separation(int a, double dx) const {
    if (!periodic[a]) return dx;
    const double L = length(a);
    if (dx > 0.5 * L)
      dx -= L;
    else if (dx < -0.5 * L)
      dx += L;
    return dx;
  }
};

}  // namespace orbita::sph
