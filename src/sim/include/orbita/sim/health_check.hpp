#pragma once
// The state check after every step: the first particle (gas, then bodies) with a non-finite
// position, velocity, acceleration, mass, internal energy, pressure, smoothing length or density,
// or with h <= 0 or density <= 0. The run driver turns a fault into a RunError.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "orbita/core/particles.hpp"

namespace orbita::sim {

struct Fault {
  bool body = false;  // a point mass (else a gas particle)
  std::uint64_t id = 0;
  std::string name;   // the body's name (bodies only)
  std::string field;  // "position", "velocity", "acceleration", "density", ...
  double value = 0;   // the offending value (one component for vectors)

  // "gas particle 17: density = -0", "body 1 (planet): velocity = nan"
  std::string describe() const;
};

// The gas fields the check reads, borrowed from any particle set that has them under the
// output names (GasParticles, or the solver's own state, which is checked without a copy).
struct GasFieldsView {
  const std::vector<std::uint64_t>* id;
  const std::vector<double>*x, *y, *z, *vx, *vy, *vz, *ax, *ay, *az, *m, *u, *P, *h, *rho;
};
template <class Gas>
GasFieldsView gas_fields_of(const Gas& g) {
  return {&g.id, &g.x,  &g.y, &g.z, &g.vx, &g.vy, &g.vz, &g.ax,
          &g.ay, &g.az, &g.m, &g.u, &g.P,  &g.h,  &g.rho};
}

// One pass over the arrays (threaded); the fault of lowest index.
std::optional<Fault> find_fault(const GasFieldsView& gas, const PointMasses& bodies);
inline std::optional<Fault> find_fault(const GasParticles& gas, const PointMasses& bodies) {
  return find_fault(gas_fields_of(gas), bodies);
}

}  // namespace orbita::sim
