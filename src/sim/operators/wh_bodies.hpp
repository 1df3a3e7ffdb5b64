#pragma once
// Stars and planets on their own Wisdom-Holman map (fixed step dt, DKD splitting), composed with
// the gas by Strang splitting: one step of length dt is
//   gas over dt/2 . [WH drift dt/2, kick dt, drift dt/2 ; gas kick dt] . gas over dt/2
// where the middle kick uses the gas <-> body forces evaluated once, at the mid-step positions
// of both, for the gas and for the bodies (which receive theirs through
// nbody::Integrator::set_external_force). Each pair force acts at the same instant on both
// sides, so the momentum exchange is exact and the planets stay on the symplectic WH map; with
// massless gas they follow the pure WH orbit. Bodies are unsoftened among themselves (the WH map
// integrates the 1/r Hamiltonian); gas-body pairs use max(h_i, point_softening).
//   W = sum_{i,k} G m_i m_k phi(r_ik, max(h_i, eps)) - sum_{k<l} G m_k m_l / r_kl
#include <memory>
#include <optional>
#include <vector>

#include "orbita/core/comm.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/nbody/integrator.hpp"
#include "orbita/sim/bodies.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sim/operator.hpp"

namespace orbita::sim {

class WisdomHolmanBodies final : public Operator {
 public:
  // Throws InputError unless [nbody] is the WH map with DKD splitting and dt > 0, and there are
  // bodies. `gas` is the driver's: the mid-step forces read it. On several ranks (`comm`) every
  // rank integrates the same bodies: the gas's pull on them is summed over the ranks in rank
  // order, and the body-body potential is rank 0's share.
  WisdomHolmanBodies(const GravityOptions& g, const std::optional<nbody::Options>& nbody,
                     BodySet& bodies, sph::GasState& gas, PhaseTimers& timers, double t0,
                     const par::Comm* comm = nullptr);
  const char* name() const override { return "bodies (WH)"; }
  double fixed_step() const override { return nbody_.dt; }
  void split_step(sph::GasState& gas) override;
  double time() const override { return wh_->time(); }
  void add_potential(const sph::GasState& gas, Conserved& c) const override;
  void bodies_changed(double t) override { restart(t); }
  void save(State& st) const override;
  void restore(const State& st) override;

 private:
  void restart(double t);

  GravityOptions opt_;
  nbody::Options nbody_;
  BodySet& bodies_;
  sph::GasState& gas_;
  PhaseTimers& timers_;
  std::unique_ptr<nbody::Integrator> wh_;
  std::vector<double> pgx_, pgy_, pgz_;  // the gas's acceleration by the bodies at mid-step
  const par::Comm* comm_ = nullptr;
};

}  // namespace orbita::sim
