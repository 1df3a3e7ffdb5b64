#pragma once
// An operator is one piece of physics that acts on the gas besides hydrodynamics: an external
// potential, self-gravity, point masses (stars, planets, sinks) moving with the gas or on their
// own Wisdom-Holman map, accretion. The gas driver (gas_system.hpp) calls, in one
// kick-drift-kick step (or substep) of length dt:
//   half kick: gas, then kick(dt/2)   drift: gas, then drift(dt)
//   evaluate:  density, hydro forces, then accelerate(gas) of each operator in order
//   closing kick: gas, then kick(dt/2)
// and after each whole step after_step(). With individual time steps, accelerate() must set or
// add the accelerations of the active particles only (gas.active[i] == 1: the others keep those
// of their last step end), and kick/drift come once per substep with the substep length.
// An operator with a fixed step (fixed_step() > 0) is composed with the gas by Strang
// splitting instead: gas over dt/2, split_step(), gas over dt/2.
#include <cmath>
#include <string>
#include <vector>

#include "orbita/core/conserved.hpp"
#include "orbita/sim/collisionless_set.hpp"
#include "orbita/sim/state.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim {

// What an after_step() pass changed.
struct Change {
  bool gas = false;          // particles removed or edited
  bool body_masses = false;  // a body's mass changed, or bodies were added
  Change& operator|=(const Change& o) {
    gas |= o.gas, body_masses |= o.body_masses;
    return *this;
  }
};

class Operator {
 public:
  virtual ~Operator() = default;
  // Name of its phase timer and of its messages.
  virtual const char* name() const = 0;

  // Adds its accelerations to the active gas (ax, ay, az), and sets those of its bodies.
  virtual void accelerate(sph::GasState& gas) {}
  // Adds its accelerations to the active collisionless particles (c.active[i] == 1), after every
  // operator's accelerate(gas) of the same evaluation.
  virtual void accelerate(CollisionlessSet& c) {}
  // Moves its bodies within the gas's kick-drift-kick (sub)steps.
  virtual void kick(double dt) {}
  virtual void drift(double dt) {}
  // Largest (sub)step its bodies allow.
  virtual double timestep() const { return INFINITY; }

  // Fixed-step operators: their step length (0: none) and the middle of the Strang splitting.
  virtual double fixed_step() const { return 0.0; }
  virtual void split_step(sph::GasState& gas) {}
  // The time its own integrator has reached (fixed-step operators).
  virtual double time() const { return 0.0; }

  // Adds its potential energy of the current state to c.potential.
  virtual void add_potential(const sph::GasState& gas, Conserved& c) const {}
  // After each step: accretion, sink creation; messages describe events.
  virtual Change after_step(sph::GasState& gas, double t, std::vector<std::string>& messages) {
    return {};
  }
  // The bodies' masses or number changed (an integrator of its own must restart from them).
  virtual void bodies_changed(double t) {}

  // On several ranks, collective: a line on what it exchanged over the run (empty: nothing).
  virtual std::string ranks_summary() const { return {}; }

  // Checkpoint: what it needs beyond the gas and the bodies to continue bit-identically.
  virtual void save(State& st) const {}
  virtual void restore(const State& st) {}
};

}  // namespace orbita::sim
