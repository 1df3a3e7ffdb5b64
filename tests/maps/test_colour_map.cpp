// Colour maps: perceptual lightness and agreement with the published tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "orbita/maps/colour_map.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/options.hpp"

namespace orbita::maps {
namespace {

// CIE L* of an sRGB colour (D65; IEC 61966-2-1 transfer function, CIE 15:2004 lightness).
double lightness(const Rgb& c) {
  auto lin = [](double v) {
    v /= 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double Y = 0.2126729 * lin(c[0]) + 0.7151522 * lin(c[1]) + 0.0721750 * lin(c[2]);
  return Y > 216.0 / 24389 ? 116 * std::cbrt(Y) - 16 : 24389.0 / 27 * Y;
}

// Sequential maps: L* rises monotonically, and evenly. The published maps are linear in
// CAM02-UCS lightness J', which is close to but not exactly CIE L*. Bounds: every one of 64 steps
// of t within 0.5..1.6 x the mean step (measured 0.76..1.23 viridis, 0.61..1.33 inferno and
// magma; a reversed or flat segment, or a kink in lightness, fails).
TEST(ColourMap, SequentialMapsHaveMonotonicEvenLightness) {
  for (const ColourMap map : {ColourMap::viridis, ColourMap::inferno, ColourMap::magma}) {
    const int n = 64;
    const double first = lightness(sample(map, 0.0)), last = lightness(sample(map, 1.0));
    const double mean = (last - first) / n;
    ASSERT_GT(mean, 0.5) << to_string(map);  // a span of more than 32 L* units
    double lo = 1e9, hi = 0;
    for (int k = 0; k < n; ++k) {
      const double step =
          lightness(sample(map, (k + 1.0) / n)) - lightness(sample(map, double(k) / n));
      lo = std::min(lo, step / mean), hi = std::max(hi, step / mean);
    }
    EXPECT_GT(lo, 0.5) << to_string(map);
    EXPECT_LT(hi, 1.6) << to_string(map);
    std::printf("%s: L* %.1f -> %.1f, steps %.2f .. %.2f of the mean\n", to_string(map).c_str(),
                first, last, lo, hi);
  }
}

// Diverging map: lightness rises to white at the middle and falls symmetrically (RdBu's two arms
// have L* within a few units of each other at equal distance from the centre).
TEST(ColourMap, DivergingMapPeaksInTheMiddle) {
  const double mid = lightness(sample(ColourMap::diverging, 0.5));
  EXPECT_GT(mid, 95.0);
  for (int k = 1; k <= 16; ++k) {
    const double d = k / 32.0;
    const double lo = lightness(sample(ColourMap::diverging, 0.5 - d));
    const double hi = lightness(sample(ColourMap::diverging, 0.5 + d));
    EXPECT_LT(lo, mid);
    EXPECT_LT(hi, mid);
    EXPECT_NEAR(lo, hi, 6.0) << "d = " << d;
    if (k > 1) {
      EXPECT_LT(lo, lightness(sample(ColourMap::diverging, 0.5 - d + 1 / 32.0)));
    }
  }
}

// Published viridis colours between the anchors at t = k / 8: the 19-step palette (t = k / 18,
// 8-bit sRGB) and two of the 13-step one (t = 7/12, 8/12), both samples of van der Walt &
// Smith's 256-entry table (matplotlib's viridis). Tolerance 3 levels: the anchor palette's own
// rounding (0.5) plus the spline's departure from the designed curve (measured below 2).
TEST(ColourMap, ViridisMatchesThePublishedPalette) {
  struct Entry {
    double t;
    int r, g, b;
  };
  for (const Entry e :
       {Entry{1 / 18.0, 72, 22, 104}, Entry{2 / 18.0, 72, 40, 120}, Entry{3 / 18.0, 68, 57, 131},
        Entry{4 / 18.0, 62, 74, 137}, Entry{5 / 18.0, 55, 90, 140}, Entry{6 / 18.0, 49, 104, 142},
        Entry{7 / 18.0, 43, 117, 142}, Entry{8 / 18.0, 38, 130, 142}, Entry{7 / 12.0, 32, 164, 134},
        Entry{8 / 12.0, 53, 183, 121}}) {
    const Rgb c = sample(ColourMap::viridis, e.t);
    EXPECT_NEAR(c[0], e.r, 3) << "t = " << e.t;
    EXPECT_NEAR(c[1], e.g, 3) << "t = " << e.t;
    EXPECT_NEAR(c[2], e.b, 3) << "t = " << e.t;
  }
}

// Anchor colours at the ends and the white centre, luminance order, and the automatic log range.
TEST(ColourMap, AnchorsAndOrdering) {
  EXPECT_EQ(sample(ColourMap::viridis, 0.0), (Rgb{0x44, 0x01, 0x54}));
  EXPECT_EQ(sample(ColourMap::viridis, 1.0), (Rgb{0xfd, 0xe7, 0x25}));
  EXPECT_EQ(sample(ColourMap::inferno, -3.0), (Rgb{0x00, 0x00, 0x04}));   // clamped
  EXPECT_EQ(sample(ColourMap::diverging, 0.5), (Rgb{0xf7, 0xf7, 0xf7}));  // white centre
  // Perceptually ordered maps: luminance (Rec. 709 weights) increases monotonically.
  for (ColourMap c : {ColourMap::viridis, ColourMap::inferno, ColourMap::magma}) {
    double last = -1;
    for (int k = 0; k <= 100; ++k) {
      const Rgb p = sample(c, k / 100.0);
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      EXPECT_GE(l, last - 0.5) << to_string(c) << " at " << k;
      last = l;
    }
  }
  const ColourScale s = auto_scale({0.0, 1e-6, 1.0, 100.0, -5.0}, true);
  EXPECT_DOUBLE_EQ(s.hi, 100.0);
  EXPECT_DOUBLE_EQ(s.lo, 1e-2);  // max x 1e-4 dominates the smallest positive value
  EXPECT_DOUBLE_EQ(s.normalise(1.0), 0.5);
}

// The galaxy maps (nebula for gas, stellar for stars): black to near white, L* rising at every
// one of 64 steps, and parse/to_string know them.
TEST(ColourMap, GalaxyMapsRiseFromBlackToWhite) {
  for (const ColourMap map : {ColourMap::nebula, ColourMap::stellar}) {
    EXPECT_LT(lightness(sample(map, 0.0)), 1.0) << to_string(map);
    EXPECT_GT(lightness(sample(map, 1.0)), 90.0) << to_string(map);
    for (int k = 0; k < 64; ++k)
      EXPECT_GT(lightness(sample(map, (k + 1.0) / 64)), lightness(sample(map, k / 64.0)))
          << to_string(map) << " step " << k;
    EXPECT_EQ(parse_colour_map(to_string(map)), map);
  }
}

}  // namespace
}  // namespace orbita::maps
