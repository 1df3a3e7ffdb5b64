#pragma once
// The composite galaxy picture: gas surface density in one colour map with the stellar surface
// density in a second one laid over it, blended by an alpha that rises with the stellar
// intensity, so the stellar disc glows over the gas where the stars dominate and the gas shows
// through between and beyond them.
#include "orbita/maps/colour_map.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/rgb_image.hpp"

namespace orbita::maps {

struct CompositeLayer {
  const Map2D* map = nullptr;  // null: the layer is absent
  ColourScale scale;
  ColourMap cmap = ColourMap::viridis;
};

// Per pixel with t_g, t_s the scaled gas and stellar values in [0, 1] (clamped): the gas colour
// C_g = cmap_g(t_g) (black without gas), the stellar colour C_s = cmap_s(t_s), alpha
// a = smoothstep(0.15, 0.85, t_s), and the picture  C = C_g (1 - a) + C_s a,  brightened by the
// screen of the two:  C' = C + (1 - C) min(C_g, C_s) 0.5  (gas glowing through a faint stellar
// halo). Rows top to bottom. Throws InputError when both layers are absent or their pixel grids
// differ.
RgbImage composite(const CompositeLayer& gas, const CompositeLayer& stars);

}  // namespace orbita::maps
