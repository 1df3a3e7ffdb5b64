#pragma once
// The exact solution of shock-tube runs (setup.type = "sod"), from the snapshot's resolved scene.
#include <optional>

#include "orbita/analysis/riemann.hpp"
#include "orbita/io/snapshot.hpp"

namespace orbita::maps {

// True when the snapshot's resolved scene has setup.type = "sod" (1D line or 3D tube).
bool is_shock_tube(const io::Snapshot& s);

// The Sod problem of the snapshot (setup.rho_left, P_left, rho_right, P_right, eos.gamma of the
// resolved scene), or nothing when it is not a shock tube. Throws InputError when a parameter is
// missing or not a number.
std::optional<analysis::ExactRiemann> shock_tube_exact(const io::Snapshot& s);

// Exact state at x and time t of the periodic Sod tube [-1, 1): the interface at x = 0 and its
// mirror at x = +-1 (right state on its left), valid until the two wave systems meet.
analysis::Primitive tube_exact(const analysis::ExactRiemann& ex,
                               const analysis::ExactRiemann& mirror, double x, double t);

}  // namespace orbita::maps
