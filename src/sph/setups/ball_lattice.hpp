#pragma once
// A close-packed lattice whose points inside the ball of radius R number about n.
#include "orbita/sph/lattice.hpp"

namespace orbita::sph {

// Points of a close-packed lattice in [-R, R]^3 lying inside r < R. The cube's target count is
// n 6/pi, corrected once by the ratio found (the lattice spacing snaps to tile the cube exactly).
LatticePoints ball_lattice(double R, double n);

}  // namespace orbita::sph
