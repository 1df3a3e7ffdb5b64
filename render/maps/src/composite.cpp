#include "orbita/maps/composite.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"

namespace orbita::maps {
namespace {

double scaled(const CompositeLayer& l, std::size_t q) {
  if (!l.map) return 0.0;
  const double t = l.scale.normalise(l.map->v[q]);
  return std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
}

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

RgbImage composite(const CompositeLayer& gas, const CompositeLayer& stars) {
  const Map2D* ref = gas.map ? gas.map : stars.map;
  if (!ref) throw InputError("render: a composite needs gas or stars");
  if (gas.map && stars.map && (gas.map->nx != stars.map->nx || gas.map->ny != stars.map->ny))
    throw InputError("render: composite layers on different pixel grids");
  const int nx = ref->nx, ny = ref->ny;
  RgbImage img{nx, ny, std::vector<std::uint8_t>(std::size_t(3) * nx * ny)};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t q = std::size_t(j) * nx + i;
      const double tg = scaled(gas, q), ts = scaled(stars, q);
      const Rgb cg = gas.map ? sample(gas.cmap, tg) : Rgb{0, 0, 0};
      const Rgb cs = stars.map ? sample(stars.cmap, ts) : Rgb{0, 0, 0};
      const double a = stars.map ? smoothstep(0.15, 0.85, ts) : 0.0;
      std::uint8_t* out = img.pixel(i, ny - 1 - j);
      for (int c = 0; c < 3; ++c) {
        const double g = cg[c] / 255.0, s = cs[c] / 255.0;
        double v = g * (1 - a) + s * a;
        v += (1 - v) * std::min(g, s) * 0.5;
        out[c] = std::uint8_t(std::lround(255 * std::clamp(v, 0.0, 1.0)));
      }
    }
  return img;
}

}  // namespace orbita::maps
