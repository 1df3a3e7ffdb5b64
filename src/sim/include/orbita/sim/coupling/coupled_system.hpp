#pragma once
// Gas (SPH) + self-gravity + point masses advanced together.
//
// Gas: the SPH module's own integrator (sph::Integrator: kick-drift-kick leapfrog, Price et al.
//   2018, PASA 35, e031, eqs. 68-72, with a global step or individual block steps, sec. 2.3.4)
//   with the acceleration a = a_hydro + a_external + a_self (tree or direct, kernel softened,
//   grad-h term) [+ a_points]; gravity and the points plug in as its sph::Coupling
//   (GravityCoupling, src/sim/coupling/gravity_coupling.hpp).
// Point masses, two ways:
//   leapfrog      : sinks (and any points) are kicked and drifted by the coupling inside the gas's
//                   KDK (sub)steps; gas <-> point and point <-> point forces are evaluated with
//                   the gas. The step is the gas's (global step, or block), also limited by the
//                   points' softening criterion.
//   wisdom_holman : star and planets move by the WH integrator (fixed step dt from [nbody],
//                   DKD splitting). One coupled step of length dt is the symmetric composition
//                     G(dt/2) . [WH drift dt/2, kick dt, drift dt/2 ; gas kick dt] . G(dt/2)
//                   where G is sph::Integrator::step over the interval (hydro + self-gravity
//                   only; sub-cycled at its stable step, or one block of individual steps) and
//                   the middle kick uses the gas-point forces evaluated once, at mid-step
//                   positions, for both the gas and the bodies (the bodies receive theirs
//                   through nbody::Integrator::set_external_force). Each pair force acts at the
//                   same instant on both sides, so momentum exchange is exact and the planets stay
//                   on the symplectic WH map; with massless gas the bodies follow the pure WH
//                   orbit.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/particles.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/core/vec3.hpp"
#include "orbita/nbody/integrator.hpp"
#include "orbita/sim/coupling/gravity_config.hpp"
#include "orbita/sim/sinks.hpp"
#include "orbita/sph/hydro.hpp"
#include "orbita/sph/integrator.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sim::coupling {

class GravityCoupling;

enum class PointMode { leapfrog, wisdom_holman };

struct CouplingConfig {
  GravityConfig gravity;
  PointMode mode = PointMode::leapfrog;
  nbody::Options nbody;                  // wisdom_holman mode (integrator wh, splitting dkd)
  std::vector<double> accretion_radius;  // per initial point mass (0 = does not accrete)
  bool sinks = false;                    // create sinks (leapfrog mode)
  bool gas_on_points = true;             // the gas's gravity acts on the points (false: passive
                                         // disc, the bodies follow the pure N-body orbit)
  sim::SinkParams sink;
};

struct Energies {
  double kinetic = 0, thermal = 0, potential = 0;
  Vec3 momentum = Vec3::Zero(), angular_momentum = Vec3::Zero();
  double total() const { return kinetic + thermal + potential; }
};

// Book-keeping of accretion and sink creation: the largest change of the total mass and of the
// total angular momentum (gas orbital + points orbital + spins, about the origin) across any one
// accretion/creation pass, which conserve both exactly up to round-off.
struct AccretionLedger {
  std::uint64_t events = 0;    // passes that removed gas (accretion or sink creation)
  std::uint64_t accreted = 0;  // gas particles removed
  double max_mass_change = 0;  // |M_after - M_before|
  double max_L_change = 0;     // |L_after - L_before|
};

class CoupledSystem {
 public:
  CoupledSystem(const sph::SphOptions& o, sph::InitialConditions ic, CouplingConfig c,
                PointMasses points);
  ~CoupledSystem();
  // The integrator and the coupling hold references into this object: neither copied nor moved.
  CoupledSystem(const CoupledSystem&) = delete;
  CoupledSystem& operator=(const CoupledSystem&) = delete;

  double time() const { return time_; }
  double next_dt() const;
  // One step (adaptive in leapfrog mode, landing exactly on t_max; fixed dt in WH mode). With
  // individual time steps a leapfrog-mode step is one block of the gas integrator.
  double step(double t_max);
  void run_to(double t_end) {
    while (time_ < t_end) step(t_end);
  }

  const sph::GasState& gas() const { return gas_; }
  sph::GasState& gas() { return gas_; }
  // Stars, planets and sinks at time(); sinks carry their accretion radius in `radius`.
  const PointMasses& points() const { return points_; }
  const std::vector<Vec3>& spins() const { return spin_; }
  // Exact energies of the current state (the gravitational potential is computed here).
  Energies energies() const;
  std::vector<std::string> take_messages() { return std::move(messages_); }
  // Hydro phases ("tree", "density", "forces") and the coupling's ("grad-h zeta",
  // "self-gravity", "points", "bodies (WH)").
  const PhaseTimers& timers() const { return hydro_->timers(); }
  std::uint64_t steps() const { return steps_; }
  // The gas integrator: substeps(), particle_updates(), bin_histogram().
  const sph::Integrator& integrator() const { return integrator_; }
  const CouplingConfig& config() const { return cfg_; }
  const AccretionLedger& accretion_ledger() const { return ledger_; }

  // Checkpoint: gas arrays, points, spins, clock, stored grad-h factors and the WH state;
  // restore(save()) continues bit-identically.
  std::map<std::string, std::vector<double>> save() const;
  void restore(const std::map<std::string, std::vector<double>>& st);

 private:
  void gas_interval(double T);  // gas integrator over T (WH mode)
  void wh_step();
  void after_step();  // sinks and accretion
  void restart_wh();

  std::unique_ptr<sph::Hydro> hydro_;
  CouplingConfig cfg_;
  sph::GasState gas_;
  PointMasses points_;
  std::vector<Vec3> spin_;
  std::vector<double> racc_;
  std::unique_ptr<GravityCoupling> coupling_;
  sph::Integrator integrator_;
  std::unique_ptr<nbody::Integrator> wh_;
  std::vector<double> pgx_, pgy_, pgz_;  // WH mode: gas acceleration from the points
  double time_ = 0;
  std::uint64_t steps_ = 0, next_sink_id_ = 1000000;
  std::vector<std::string> messages_;
  AccretionLedger ledger_;
};

}  // namespace orbita::sim::coupling
