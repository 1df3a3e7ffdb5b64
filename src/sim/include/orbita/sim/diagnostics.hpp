#pragma once
// Conserved quantities and osculating elements of point masses (shared by every model).
#include "orbita/core/conserved.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/sim/model.hpp"

namespace orbita::sim {

// Kinetic and pairwise potential energy (G = 1), momentum and angular momentum of the bodies.
Conserved point_mass_diagnostics(const PointMasses& b);

// Positions, velocities and elements about body 0 (mu = m0 + m_i); body 0's own elements are
// NaN. Bodies are matched to `ids` (the run's initial bodies): a body gone is written as NaN.
io::OrbitsRow orbits_row(double t, const PointMasses& b, const std::vector<std::uint64_t>& ids);

}  // namespace orbita::sim
