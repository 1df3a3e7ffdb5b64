#pragma once
// The point masses of a gas run (stars, planets, sinks): their state, the intrinsic angular
// momentum (spin) each has gathered by accretion, and the accretion radius of each (0: does not
// accrete). Owned by the gas driver; the operators that move, accelerate or feed them share it.
#include <cstdint>
#include <string>
#include <vector>

#include "orbita/core/conserved.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/core/vec3.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim {

struct BodySet {
  PointMasses points;
  std::vector<Vec3> spin;
  std::vector<double> accretion_radius;

  std::size_t size() const { return points.size(); }
  // Appends a body of no physical radius (a sink) with id, spin and accretion radius.
  void add(std::uint64_t id, double m, const Vec3& x, const Vec3& v, const Vec3& s, double r_acc);
};

// Kinetic and thermal energy, momentum, angular momentum about the origin (bodies' spins
// included) and mass of the gas and the bodies: everything of Conserved but the potential energy
// and the time.
Conserved kinematic_totals(const sph::GasState& gas, const BodySet& bodies);

}  // namespace orbita::sim
