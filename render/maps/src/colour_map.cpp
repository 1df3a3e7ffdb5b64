// Colour maps: anchor colours interpolated in CIELAB and tabulated (colour_map.hpp).
#include "orbita/maps/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace orbita::maps {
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

// CIELAB (D65 white, sRGB primaries; CIE 15:2004 and IEC 61966-2-1) for interpolating between
// anchors in a perceptual space: the published maps were designed as smooth curves with
// lightness rising linearly in CAM02-UCS, so chords in sRGB would bend the lightness between
// anchors; Catmull-Rom curves through the anchors in L*a*b* follow them more closely
// (tests/maps/test_colour_map.cpp compares with published table values).
using Lab = std::array<double, 3>;

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double linear_to_srgb(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
constexpr double kWhite[3] = {0.95047, 1.0, 1.08883};  // D65, Y = 1

Lab to_lab(const Rgb& c) {
  const double r = srgb_to_linear(c[0] / 255.0), g = srgb_to_linear(c[1] / 255.0),
               b = srgb_to_linear(c[2] / 255.0);
  const double xyz[3] = {0.4124564 * r + 0.3575761 * g + 0.1804375 * b,
                         0.2126729 * r + 0.7151522 * g + 0.0721750 * b,
                         0.0193339 * r + 0.1191920 * g + 0.9503041 * b};
  double f[3];
  for (int i = 0; i < 3; ++i) {
    const double t = xyz[i] / kWhite[i];
    f[i] = t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116;
  }
  return {116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])};
}

Rgb from_lab(const Lab& lab) {
  const double fy = (lab[0] + 16) / 116, f[3] = {fy + lab[1] / 500, fy, fy - lab[2] / 200};
  double xyz[3];
  for (int i = 0; i < 3; ++i)
    xyz[i] = kWhite[i] * (f[i] > 6.0 / 29 ? f[i] * f[i] * f[i] : (116 * f[i] - 16) * 27 / 24389);
  const double lin[3] = {3.2404542 * xyz[0] - 1.5371385 * xyz[1] - 0.4985314 * xyz[2],
                         -0.9692660 * xyz[0] + 1.8760108 * xyz[1] + 0.0415560 * xyz[2],
                         0.0556434 * xyz[0] - 0.2040259 * xyz[1] + 1.0572252 * xyz[2]};
  Rgb c{};
  for (int i = 0; i < 3; ++i)
    c[i] = std::uint8_t(
        std::lround(255 * std::clamp(linear_to_srgb(std::max(0.0, lin[i])), 0.0, 1.0)));
  return c;
}

// The anchors of one map in L*a*b*, converted once (immutable afterwards).
template <std::size_t N>
struct LabAnchors {
  std::array<Lab, N> lab;
  explicit LabAnchors(const Rgb (&a)[N]) {
    for (std::size_t k = 0; k < N; ++k) lab[k] = to_lab(a[k]);
  }
};

// Uniform Catmull-Rom spline through the anchors in L*a*b* (C1; reflected end tangents), or
// straight segments when `smooth` is false (the diverging map, whose two arms meet at white).
template <std::size_t N>
Rgb interpolate_exact(const LabAnchors<N>& anchors, double t, bool smooth) {
  const auto& a = anchors.lab;
  t = std::clamp(t, 0.0, 1.0) * double(N - 1);
  const std::size_t k = std::min<std::size_t>(std::size_t(t), N - 2);
  const double f = t - double(k);
  Lab out{};
  for (int i = 0; i < 3; ++i) {
    const double p1 = a[k][i], p2 = a[k + 1][i];
    if (!smooth) {
      out[i] = (1 - f) * p1 + f * p2;
      continue;
    }
    const double p0 = k > 0 ? a[k - 1][i] : 2 * p1 - p2;
    const double p3 = k + 2 < N ? a[k + 2][i] : 2 * p2 - p1;
    const double f2 = f * f, f3 = f2 * f;
    out[i] = 0.5 * (2 * p1 + (p2 - p0) * f + (2 * p0 - 5 * p1 + 4 * p2 - p3) * f2 +
                    (3 * p1 - p0 - 3 * p2 + p3) * f3);
  }
  return from_lab(out);
}

// interpolate_exact tabulated once per map on 4096 points (nearest entry: t within 1.2e-4, far
// below one 8-bit level), so colouring a picture costs a look-up per pixel.
constexpr int kTable = 4096;
template <std::size_t N>
std::vector<Rgb> tabulate(const Rgb (&rgb)[N], bool smooth) {
  const LabAnchors<N> anchors(rgb);
  std::vector<Rgb> v(kTable);
  for (int k = 0; k < kTable; ++k) v[k] = interpolate_exact(anchors, k / (kTable - 1.0), smooth);
  return v;
}

// Galaxy pictures (galaxy_maps.hpp): gas in `nebula`, black through indigo and violet to a pale
// lavender; stars in `stellar`, black through brown and orange to cream white. Our own anchors,
// lightness rising monotonically (tests/maps/test_colour_map.cpp).
constexpr Rgb kNebula[] = {{0x00, 0x00, 0x00}, {0x0d, 0x08, 0x2e}, {0x22, 0x16, 0x63},
                           {0x45, 0x2a, 0x9c}, {0x75, 0x4b, 0xc8}, {0xa8, 0x82, 0xe6},
                           {0xd6, 0xc4, 0xf7}, {0xf6, 0xf0, 0xff}};
constexpr Rgb kStellar[] = {{0x00, 0x00, 0x00}, {0x2a, 0x10, 0x05}, {0x5c, 0x25, 0x08},
                            {0x96, 0x43, 0x10}, {0xcf, 0x6f, 0x25}, {0xf0, 0xa4, 0x50},
                            {0xfb, 0xd6, 0x98}, {0xff, 0xf6, 0xe6}};

const std::vector<Rgb>& table(ColourMap map) {
  // Built on first use, constant afterwards (thread-safe static initialisation).
  static const std::array<std::vector<Rgb>, 6> tables{
      tabulate(kViridis, true),    tabulate(kInferno, true), tabulate(kMagma, true),
      tabulate(kDiverging, false), tabulate(kNebula, true),  tabulate(kStellar, true)};
  switch (map) {
    case ColourMap::viridis:
      return tables[0];
    case ColourMap::inferno:
      return tables[1];
    case ColourMap::magma:
      return tables[2];
    case ColourMap::diverging:
      return tables[3];
    case ColourMap::nebula:
      return tables[4];
    case ColourMap::stellar:
      return tables[5];
  }
  return tables[0];
}

}  // namespace

Rgb sample(ColourMap map, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  return table(map)[std::size_t(std::lround(t * (kTable - 1)))];
}

}  // namespace orbita::maps
