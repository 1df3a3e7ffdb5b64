#include "orbita/render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orbita::render {
namespace {

// Anchor colours, evenly spaced in t. viridis/inferno/magma: the hex colours that the viridis
// family publishes as its 9- and 10-step palettes; RdBu: ColorBrewer (Brewer 2002), reversed so
// blue is low.
constexpr Rgb kViridis[] = {{0x44, 0x01, 0x54}, {0x47, 0x2d, 0x7b}, {0x3b, 0x52, 0x8b},
                            {0x2c, 0x72, 0x8e}, {0x21, 0x91, 0x8c}, {0x28, 0xae, 0x80},
                            {0x5e, 0xc9, 0x62}, {0xad, 0xdc, 0x30}, {0xfd, 0xe7, 0x25}};
constexpr Rgb kInferno[] = {{0x00, 0x00, 0x04}, {0x1b, 0x0c, 0x41}, {0x4a, 0x0c, 0x6b},
                            {0x78, 0x1c, 0x6d}, {0xa5, 0x2c, 0x60}, {0xcf, 0x44, 0x46},
                            {0xed, 0x69, 0x25}, {0xfb, 0x9b, 0x06}, {0xf7, 0xd1, 0x3d},
                            {0xfc, 0xff, 0xa4}};
constexpr Rgb kMagma[] = {{0x00, 0x00, 0x04}, {0x18, 0x0f, 0x3d}, {0x44, 0x0f, 0x76},
                          {0x72, 0x1f, 0x81}, {0x9e, 0x2f, 0x7f}, {0xcd, 0x40, 0x71},
                          {0xf1, 0x60, 0x5d}, {0xfd, 0x96, 0x68}, {0xfe, 0xca, 0x8d},
                          {0xfc, 0xfd, 0xbf}};
constexpr Rgb kDiverging[] = {{0x21, 0x66, 0xac}, {0x43, 0x93, 0xc3}, {0x92, 0xc5, 0xde},
                              {0xd1, 0xe5, 0xf0}, {0xf7, 0xf7, 0xf7}, {0xfd, 0xdb, 0xc7},
                              {0xf4, 0xa5, 0x82}, {0xd6, 0x60, 0x4d}, {0xb2, 0x18, 0x2b}};

template <std::size_t N>
Rgb lerp(const Rgb (&a)[N], double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * double(N - 1);
  const std::size_t k = std::min<std::size_t>(std::size_t(t), N - 2);
  const double f = t - double(k);
  Rgb c{};
  for (int i = 0; i < 3; ++i)
    c[i] = std::uint8_t(std::lround((1 - f) * a[k][i] + f * a[k + 1][i]));
  return c;
}

}  // namespace

Rgb sample(Colormap map, double t) {
  switch (map) {
    case Colormap::viridis: return lerp(kViridis, t);
    case Colormap::inferno: return lerp(kInferno, t);
    case Colormap::magma: return lerp(kMagma, t);
    case Colormap::diverging: return lerp(kDiverging, t);
  }
  return lerp(kViridis, t);
}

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

RgbImage colourise(const Map2D& m, const ColourScale& s, Colormap map) {
  RgbImage img{m.nx, m.ny, {}};
  img.rgb.resize(std::size_t(3) * m.nx * m.ny);
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const Rgb c = sample(map, s.normalise(m.at(i, j)));
      std::copy(c.begin(), c.end(), img.pixel(i, m.ny - 1 - j));
    }
  return img;
}

}  // namespace orbita::render
