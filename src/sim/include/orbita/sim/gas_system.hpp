#pragma once
// The gas driver: SPH gas and everything that acts on it (operator.hpp), advanced together.
//
// Time integration (Price et al. 2018, PASA 35, e031, sec. 2.3):
//   leapfrog, global step dt = min(Courant, force, operators' limits) (eqs. 68-74):
//     half_kick(dt/2)  drift(dt)  predict  evaluate  closing_kick(dt/2)
//   leapfrog, individual power-of-two steps (sec. 2.3.4, as in Phantom): a block of length T in
//     substeps from one particle's step end to the next (an integer clock of 2^max_bins ticks):
//     particles starting a step get half_kick(dt_i/2); every particle is drifted; inactive ones
//     are predicted (v, u, and rho by the continuity equation); active ones are evaluated and get
//     closing_kick(dt_i/2) and a new bin; the Saitoh & Makino (2009) limiter keeps neighbours'
//     steps within 2^bin_difference and wakes up inactive particles;
//   euler (the lecture): x += v dt, v += a dt, u += du/dt dt with the derivatives of the start.
//   evaluate = density and hydro forces (Hydro), then each operator's accelerate().
// With a fixed-step operator (Wisdom-Holman bodies) a step is the Strang composition
//   gas over dt/2 . split_step . gas over dt/2,
// the gas intervals covered by equal steps (or blocks) no longer than the gas allows.
// After each step the operators' after_step (accretion, sink creation).
// Collisionless particles (dark matter, stars: collisionless_set.hpp) share the clock: in a
// global step they are kicked and drifted with the gas; in a block each has its own bin from
// its acceleration criterion, and a substep ends at the next step end of either kind. Their
// gravity comes from the same tree as the gas's (self_gravity.hpp). A run may have no gas when
// it has collisionless particles.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/comm.hpp"
#include "orbita/core/conserved.hpp"
#include "orbita/core/domain.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/sim/bodies.hpp"
#include "orbita/sim/collisionless_set.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sim/operator.hpp"
#include "orbita/sph/hydro.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sim {

struct AccretionLedger;
namespace dist {
class Distribution;
}

class GasSystem {
 public:
  // Builds the operators the physics names (then `extra` ones, in order), computes density,
  // forces and stable steps. Throws InputError for combinations the physics cannot run.
  // On several ranks (`comm`, every rank given the same `ic`) each rank keeps and advances the
  // particles of its part of space (distributed/distribution.hpp); gas(), save() and the
  // per-particle counts are then this rank's, while time steps, conserved() and domain() are
  // the whole system's (collective: every rank calls them in the same order).
  GasSystem(const GasPhysics& physics, sph::InitialConditions ic, PointMasses bodies = {},
            std::vector<std::unique_ptr<Operator>> extra = {},
            std::shared_ptr<const par::Comm> comm = nullptr);
  ~GasSystem();
  // Operators hold references into this object.
  GasSystem(const GasSystem&) = delete;
  GasSystem& operator=(const GasSystem&) = delete;

  double time() const { return time_; }
  // The step the driver takes next: the fixed step, or the gas's (block) step.
  double next_dt() const;
  // One step, not beyond t_max (adaptive steps land on it exactly; a fixed step ignores it).
  // Returns the step taken.
  double step(double t_max);
  void run_to(double t_end);

  // Conserved quantities of the gas and the bodies, the potential energy computed now.
  Conserved conserved() const;
  const sph::GasState& gas() const { return gas_; }
  sph::GasState& gas() { return gas_; }
  const PointMasses& bodies() const { return bodies_.points; }
  const CollisionlessSet& collisionless() const { return *coll_; }
  const BodySet& body_set() const { return bodies_; }
  sph::Hydro& hydro() { return *hydro_; }
  const sph::Hydro& hydro() const { return *hydro_; }
  const sph::SphOptions& options() const { return hydro_->options(); }
  // The region: periodic axes from the box, open axes the gas's current extent.
  Domain domain() const;
  std::vector<std::string> take_messages() { return std::move(messages_); }
  // Phases: "tree", "density", "forces", "limiter" (Hydro), the kick-drift-kick phases and one
  // per operator.
  const PhaseTimers& timers() const { return hydro_->timers(); }
  // Null unless the run accretes (bodies with accretion radii, or sinks).
  const AccretionLedger* accretion_ledger() const;

  // Work done: steps, substeps (force evaluations) and particle updates (sum over substeps of
  // the active particles), and the particle steps started per bin in the last block.
  std::uint64_t steps() const { return steps_; }
  std::uint64_t substeps() const { return substeps_; }
  std::uint64_t particle_updates() const { return particle_updates_; }
  const std::vector<std::uint64_t>& bin_histogram() const { return histogram_; }

  // Null on one rank.
  const dist::Distribution* distribution() const { return dist_.get(); }
  // On several ranks, collective: the operators' lines on their exchanges
  // (Operator::ranks_summary).
  std::string operators_ranks_summary() const;

  // Checkpoint: restore(save()) continues bit-identically. On several ranks save() is this
  // rank's part and restore() takes a whole checkpoint (with 'mpi_counts' from the gather,
  // distributed_model.cpp) and keeps this rank's particles.
  State save() const;
  // The same checkpoint as views of the particle arrays (no copy), for writing.
  StateSnapshot save_snapshot() const;
  void restore(const State& st);

 private:
  void add_gravity_operators(const GasPhysics& physics);
  // Kick-drift-kick phases (gas_step.cpp, block_step.cpp).
  void evaluate();
  void advance(double dt);  // one synchronised step of the gas and the operators' bodies
  void euler_step(double dt);
  void leapfrog_step(double dt);
  void block(double T);
  void block_substep(std::uint64_t t, std::uint64_t next, double tick);
  void block_rebin(std::uint64_t t, std::uint64_t N, double tick, int top);
  void start_particle_step(std::size_t i, int bin, std::uint64_t t, std::uint64_t N, double tick);
  void start_collisionless_step(std::size_t i, int bin, std::uint64_t t, std::uint64_t N,
                                double tick);
  void collisionless_closing_kicks(double tick);  // the active ones, at their step end
  void gas_interval(double T);                    // equal steps covering T (fixed-step composition)
  void kick_operators(double dt);
  void drift_operators(double dt);
  // Time steps (gas_timestep.cpp).
  void initialise();
  void refresh();
  void stable_steps(bool separate_pass);
  void reduce_next_step();
  double block_dt() const;
  const std::vector<double>& limiter_caps() const;  // the caps of the last stable_steps()
  static void release(std::vector<double>& scratch);
  double operator_timestep() const;
  void after_step();
  void check_finite() const;
  void restore_collisionless(const State& st);
  // Whether this rank counts the particles every rank holds (the bodies and the collisionless
  // particles) in its totals: on several ranks rank 0 counts them.
  bool counts_replicated() const;

  std::unique_ptr<sph::Hydro> hydro_;
  std::unique_ptr<dist::Distribution> dist_;  // several ranks only
  double dt_all_ = 0;                         // with dist_: the step, reduced over the ranks
  sph::GasState gas_;
  BodySet bodies_;
  // Owned through a pointer so that const diagnostics can refresh its Potentials (output only).
  std::unique_ptr<CollisionlessSet> coll_;
  std::vector<std::unique_ptr<Operator>> operators_;
  Operator* split_ = nullptr;  // the fixed-step operator, if any
  const AccretionLedger* ledger_ = nullptr;
  double time_ = 0;
  std::uint64_t steps_ = 0, substeps_ = 0, particle_updates_ = 0;
  std::vector<std::uint64_t> histogram_;
  // Scratch: per-particle steps, released after each use; the limiter caps of the last
  // stable_steps(), the force loop's (Hydro::limiter_caps, read in place) or a separate pass's.
  std::vector<double> work_, cap_;
  bool caps_from_forces_ = false;
  std::vector<std::string> messages_;
};

}  // namespace orbita::sim
