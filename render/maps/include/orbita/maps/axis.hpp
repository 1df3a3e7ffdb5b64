#pragma once
// Lines of sight and the image-plane axes they define.

namespace orbita::maps {

// Line of sight: z looks at the (x, y) plane, y at (x, z), x at (y, z).
enum class Axis { x, y, z };

// Image-plane axes (u, v) and line-of-sight axis w for a view along `a`:
// z -> (x, y | z), y -> (x, z | y), x -> (y, z | x).
struct PlaneAxes {
  int u, v, w;
};
PlaneAxes plane_axes(Axis a);

}  // namespace orbita::maps
