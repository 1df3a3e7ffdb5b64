#pragma once
// A Model is one kind of simulation: point masses alone (N-body), or gas with what acts on it
// (the gas driver, gas_system.hpp). The run driver (run.hpp) owns time-stepping policy, output,
// progress and checkpoints; a Model only knows its physics. All state needed to continue a run is
// in save()/restore().
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orbita/core/collisionless.hpp"
#include "orbita/core/comm.hpp"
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

// On several MPI ranks, what one rank writes to its own part file of an output
// (orbita/io/parts.hpp): its gas, lent, and its checkpoint entries, split into the per-particle
// ones (in the part) and those every rank holds alike (written once, by rank 0).
struct RankShare {
  ParticleGroupView gas;
  StateSnapshot particles, shared;
};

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
  // The gas output fields as a view of the model's own arrays (valid while it is not stepped),
  // so that a snapshot copies no particle data; nullopt: not lent, snapshots copy gas().
  virtual std::optional<ParticleGroupView> gas_view() const { return std::nullopt; }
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
  // Particle updates so far: the particles advanced, summed over steps (with individual time
  // steps, the active ones of each substep), for the run's particle-steps per second.
  virtual std::uint64_t particle_steps() const = 0;
  // On several ranks, what the last step exchanged between them (one line; collective: every
  // rank calls it); empty on one rank.
  virtual std::string exchange_summary() const { return {}; }
  // Particles of every kind (gas, collisionless, point masses) now.
  virtual std::size_t particle_count() const { return bodies().size(); }

  // Checkpoint/restart: restore(save()) continues bit-identically.
  virtual State save() const = 0;
  // The checkpoint to write: by default a copy of save(); a model may lend its arrays instead.
  virtual StateSnapshot save_snapshot() const {
    StateSnapshot s;
    s.owned = save();
    return s;
  }
  virtual void restore(const State& state) = 0;
  // This rank's share of an output when the model runs on several ranks; nullopt on one.
  virtual std::optional<RankShare> rank_share() const { return std::nullopt; }
};

// What building a model needs from the scene besides its tables, and what a file setup
// ([setup] type = "file", src/sim/setups/file_setup.hpp) hands back to the scene.
struct ModelContext {
  std::filesystem::path scene_dir;        // relative paths of the scene are from here
  std::optional<UnitSystem> scene_units;  // the scene's [units], when it has the table
  // Set by a file setup: the run's units (the file's when the scene has none), the original
  // run's checkpoint and resolved scene (an Orbita snapshot), what was assumed.
  std::optional<UnitSystem> run_units;
  std::optional<State> checkpoint;
  std::map<std::string, std::string> origin_parameters;
  bool has_points = false;
  std::vector<std::string> messages;
  // The ranks the run is on (null: one); every rank builds the same set-up, then keeps its part.
  std::shared_ptr<const par::Comm> comm;
};

// Builds the model a scene describes (reads its keys; unknown keys are caught by Config::finish):
// the gas model for scenes with [sph] or [setup], the N-body model otherwise.
std::unique_ptr<Model> make_model(Section root, ModelContext& ctx);

std::unique_ptr<Model> make_nbody_model(Section root);
// The gas driver a gas scene describes, and the Model around one. Without a context a file
// setup's path is relative to the working directory.
std::unique_ptr<GasSystem> make_gas_system(Section root, ModelContext* ctx = nullptr);
// On several ranks (sys->distribution()) the Model gathers: outputs and checkpoints to rank 0,
// diagnostics and counts over every rank (distributed/distributed_model.cpp).
std::unique_ptr<Model> make_gas_model(std::unique_ptr<GasSystem> sys);

}  // namespace orbita::sim
