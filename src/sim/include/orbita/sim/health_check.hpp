#pragma once
// The state check after every step: the first particle (gas, then bodies) with a non-finite
// position, velocity, acceleration, mass, internal energy, pressure, smoothing length or density,
// or with h <= 0 or density <= 0. The run driver turns a fault into a RunError.
#include <cstdint>
#include <optional>
#include <string>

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

// One pass over the arrays (threaded); the fault of lowest index.
std::optional<Fault> find_fault(const GasParticles& gas, const PointMasses& bodies);

}  // namespace orbita::sim
