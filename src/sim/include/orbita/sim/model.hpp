#pragma once
// A Model is one kind of simulation: point masses alone (N-body), or gas with what acts on it
// (the gas driver, gas_system.hpp). The run driver (run.hpp) owns time-stepping policy, output,
// progress and checkpoints; a Model only knows its physics. All state needed to continue a run is
// in save()/restore().
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/collisionless.hpp"
#include "orbita/core/config.hpp"
#include "orbita/core/conserved.hpp"
#include "orbita/core/domain.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/core/units.hpp"
#include "orbita/sim/health_check.hpp"
#include "orbita/sim/state.hpp"

namespace orbita::sim {

class GasSystem;

class Model {
 public:
  virtual ~Model() = default;
  virtual double time() const = 0;
  // Advances one step. Adaptive models must not step beyond t_max (output times land exactly);
  // fixed-step models may ignore it.
  virtual void step(double t_max) = 0;
  // The step the model would take next (for the progress line and time series).
  virtual double dt() const = 0;

  // Output views, synchronised to time(). Either may be empty.
  virtual GasParticles gas() const { return {}; }
  virtual PointMasses bodies() const { return {}; }
  virtual CollisionlessParticles collisionless(CollisionlessType) const { return {}; }
  // The simulated region (bounds, periodic axes, dimension), written into every snapshot header.
  virtual Domain domain() const { return {}; }
  // The first non-finite or non-positive value of the state (health_check.hpp), if any; checked
  // after every step, so a model may override it to read its arrays without copying them.
  virtual std::optional<Fault> find_fault() const { return sim::find_fault(gas(), bodies()); }
  // Conserved quantities of the whole system, synchronised to time().
  virtual Conserved diagnostics() const = 0;
  // Human-readable events since the last call (collisions, ejections, sinks formed...).
  virtual std::vector<std::string> take_messages() { return {}; }
  virtual const PhaseTimers& timers() const = 0;

  // Checkpoint/restart: restore(save()) continues bit-identically.
  virtual State save() const = 0;
  virtual void restore(const State& state) = 0;
};

// Builds the model a scene describes (reads its keys; unknown keys are caught by Config::finish):
// the gas model for scenes with [sph] or [setup], the N-body model otherwise.
std::unique_ptr<Model> make_model(Section root, const UnitSystem& units);

std::unique_ptr<Model> make_nbody_model(Section root);
// The gas driver a gas scene describes, and the Model around one.
std::unique_ptr<GasSystem> make_gas_system(Section root);
std::unique_ptr<Model> make_gas_model(std::unique_ptr<GasSystem> sys);

}  // namespace orbita::sim
