#pragma once
// Small helpers between io snapshots and the renderer: views over read-back datasets, and the
// projection of 3D positions onto the image plane of a line of sight.
#include <array>
#include <string>

#include "orbita/core/field.hpp"
#include "orbita/core/vec3.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/render/options.hpp"

namespace orbita::render::detail {

// A view over a group read back from a snapshot (row-major count x components datasets).
ParticleGroupView group_view(const io::ParticleGroup& g, const std::string& kind);

// Image-plane axes (u, v) and line-of-sight axis w for a view along `a`:
// z -> (x, y | z), y -> (x, z | y), x -> (y, z | x).
struct PlaneAxes {
  int u, v, w;
};
PlaneAxes plane_axes(Axis a);

// Axis-aligned box in the image plane.
struct Extent {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool set = false;  // false until the first include()
  bool empty() const { return !(x1 > x0 && y1 > y0); }
  void include(double x, double y);
  // Grows by `frac` of its size on each side and to a square (the frame aspect).
  Extent padded_square(double frac) const;
};

}  // namespace orbita::render::detail
