#include "orbita/maps/colour_scale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orbita::maps {

double ColourScale::normalise(double v) const {
  if (log) {
    if (!(v > 0)) return 0.0;
    return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  }
  return (v - lo) / (hi - lo);
}

ColourScale auto_scale(const std::vector<double>& v, bool log) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : v) {
    if (!std::isfinite(x) || (log && !(x > 0))) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (!(lo <= hi)) return log ? ColourScale{1e-4, 1, true} : ColourScale{0, 1, false};
  if (log) {
    lo = std::max(lo, hi * 1e-4);
    if (lo == hi) lo = hi / 1.01, hi *= 1.01;
    return {lo, hi, true};
  }
  if (lo == hi) {
    const double d = lo == 0 ? 1.0 : 0.01 * std::abs(lo);
    lo -= d, hi += d;
  }
  return {lo, hi, false};
}

RgbImage colourise(const Map2D& m, const ColourScale& s, ColourMap map) {
  RgbImage img{m.nx, m.ny, {}};
  img.rgb.resize(std::size_t(3) * m.nx * m.ny);
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const Rgb c = sample(map, s.normalise(m.at(i, j)));
      std::copy(c.begin(), c.end(), img.pixel(i, m.ny - 1 - j));
    }
  return img;
}

}  // namespace orbita::maps
