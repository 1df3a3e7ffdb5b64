#pragma once
// The N-body integrator interface. One integrator per file behind it (REBOUND style); the
// simulation driver only sees this header and `make_integrator`.
//
// State contract (for bit-identical checkpoint/restart): everything an integrator needs to continue
// is returned by `save()` as named arrays of doubles and restored by `restore()`; nothing lives in
// hidden statics.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/particles.hpp"
#include "orbita/nbody/options.hpp"

namespace orbita::nbody {

// Something that happened during a step that the user should be told about.
struct Event {
  enum class Kind { collision, ejection, encounter_start, encounter_end };
  Kind kind;
  double time;
  std::string description;  // e.g. "Saturn merged into Jupiter", "Uranus ejected (r = 1e3)"
};

// Extra acceleration on the bodies, e.g. the gas disc's gravity (disc coupling,
// docs/collapse_and_discs.md). Called with barycentric positions; must fill `acc` (size = number of
// bodies). Applied as a kick.
using ExternalForce = std::function<void(const PointMasses& bodies, std::vector<Vec3>& acc)>;

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  // Takes the initial barycentric state at time t0.
  virtual void init(const PointMasses& bodies, double t0) = 0;
  // Advances by one step (dt from the options; adaptive integrators may take their own).
  virtual void step() = 0;
  // Steps until time() reaches t. Adaptive integrators shorten the last step to end exactly at t;
  // fixed-step ones stop at the last step boundary not beyond t (within dt/2 of it).
  virtual void integrate_to(double t);
  // One step, except that an adaptive integrator shortens it so as not to pass t_max (output
  // times then land exactly). Fixed-step integrators take their ordinary step.
  virtual void step_toward(double t_max) {
    (void)t_max;
    step();
  }
  virtual double time() const = 0;
  // Barycentric state at time(), synchronised and with correctors applied, without disturbing
  // the (possibly unsynchronised) internal state.
  virtual PointMasses synchronised() const = 0;
  // The same into `out`, reusing its storage: for an output every step, an integrator that
  // overrides this allocates nothing once `out` holds these bodies. Default: out = synchronised().
  virtual void synchronised_into(PointMasses& out) const { out = synchronised(); }
  // Whether the internal state (masses, coordinates) is all finite: the run's per-step health
  // check. A bad value propagates to every later state, so this looks at the integrator's own
  // arrays (common/finite.hpp) and costs a pass over them; only when it fails does the run
  // synchronise to name the body.
  virtual bool state_finite() const = 0;
  // Collisions, ejections and encounters since the last call.
  virtual std::vector<Event> take_events() { return {}; }
  virtual void set_external_force(ExternalForce f) { external_ = std::move(f); }

  // Checkpoint: all state as named arrays; restore(save()) continues bit-identically.
  virtual std::map<std::string, std::vector<double>> save() const = 0;
  virtual void restore(const std::map<std::string, std::vector<double>>& state,
                       const PointMasses& bodies) = 0;

 protected:
  ExternalForce external_;
};

std::unique_ptr<Integrator> make_integrator(const Options& opts);

}  // namespace orbita::nbody
