#pragma once
// Colour maps: the colour of each t in [0, 1].
#include <array>
#include <cstdint>

namespace orbita::maps {

enum class ColourMap { viridis, inferno, magma, diverging, nebula, stellar };

using Rgb = std::array<std::uint8_t, 3>;

// Colour at t in [0, 1] (clamped; NaN gives t = 0). viridis/inferno/magma: Catmull-Rom curves in
// CIELAB through the published 9-10 anchor colours of van der Walt & Smith's maps (the hex
// palettes of their 9/10-step versions); `diverging`: ColorBrewer RdBu reversed, white at 0.5,
// straight segments in CIELAB. Lightness rises monotonically (diverging: to the middle); the
// tests compare with the published 256-entry tables. nebula (gas) and stellar (stars): the
// galaxy pictures' maps, Catmull-Rom in CIELAB through our own anchors (colour_map.cpp).
Rgb sample(ColourMap map, double t);

}  // namespace orbita::maps
