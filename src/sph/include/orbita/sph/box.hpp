#pragma once
// The simulation domain: per-axis bounds and periodicity. Open axes ignore the bounds.
#include <array>
#include <cmath>

namespace orbita::sph {

struct Box {
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};

  double length(int a) const { return hi[a] - lo[a]; }
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  // Maps a coordinate back into [lo, hi) on a periodic axis (no-op on open axes). A particle
  // that left by less than a box length (every sane step) is moved by one L, as always; one far
  // out (a diverging run, a damaged checkpoint) by a whole number of L at once, and a
  // non-finite one is left for the state check to report.
  double wrap(int a, double x) const {
    if (!periodic[a] || !std::isfinite(x)) return x;
    const double L = length(a);
    if (x >= hi[a] + L || x < lo[a] - L) {
      x -= L * std::floor((x - lo[a]) / L);
      if (!(x >= lo[a] - L && x < hi[a] + L)) x = lo[a];  // beyond double precision: any point
    }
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
