#pragma once
// Scalar -> colour: values mapped onto [0, 1] (linear or logarithmic, fixed or automatic range),
// and maps coloured through a colour map.
#include <vector>

#include "orbita/maps/colour_map.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/rgb_image.hpp"

namespace orbita::maps {

// Maps values onto [0, 1]: linear, or log10 (values <= 0 go below the range).
struct ColourScale {
  double lo = 0, hi = 1;
  bool log = false;
  double normalise(double v) const;
};

// A range covering the finite (and, for log, positive) values of `v`: [min, max] for linear; for
// log [max * 1e-4 or the smallest positive value, whichever is larger, max]. Falls back to [0, 1]
// (or [1e-4, 1] in log) when nothing qualifies; a flat map gets a +-1 % (or x/1.01) range.
ColourScale auto_scale(const std::vector<double>& v, bool log);

// Colours a map (row 0 at the bottom) into a picture (row 0 at the top).
RgbImage colourise(const Map2D& m, const ColourScale& s, ColourMap map);

}  // namespace orbita::maps
