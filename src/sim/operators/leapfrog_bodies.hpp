#pragma once
// Point masses moved with the gas (sinks, and stars or planets with [gravity] bodies =
// "leapfrog"): kicked and drifted inside the gas's kick-drift-kick (sub)steps, so a step of the
// bodies is the gas's. Each evaluation adds the gas <-> body forces (the gas side for the active
// particles, the bodies from all gas: they live on the smallest step) and the body <-> body
// forces (Plummer, softened by the larger of the two softening lengths). Softening of body k:
// max(point_softening, its accretion radius). Its step limit is C_force sqrt(eps_k / |a_k|)
// (Price et al. 2018, eq. 74 with the body's softening length). On several ranks (`comm`) every
// rank holds the same bodies; their pull from each rank's gas is summed in rank order.
//   W = sum_{i,k} G m_i m_k phi(r_ik, max(h_i, eps_k)) - sum_{k<l} G m_k m_l / sqrt(r_kl^2 +
//   eps_kl^2)
#include <vector>

#include "orbita/core/comm.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/sim/bodies.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sim/operator.hpp"

namespace orbita::sim {

class LeapfrogBodies final : public Operator {
 public:
  LeapfrogBodies(const GravityOptions& g, double force_factor, BodySet& bodies, PhaseTimers& timers,
                 const par::Comm* comm = nullptr);
  const char* name() const override { return "points"; }
  void accelerate(sph::GasState& gas) override;
  void kick(double dt) override;
  void drift(double dt) override;
  double timestep() const override;
  void add_potential(const sph::GasState& gas, Conserved& c) const override;

 private:
  std::vector<double> softening() const;

  GravityOptions opt_;
  double force_factor_;
  BodySet& bodies_;
  PhaseTimers& timers_;
  const par::Comm* comm_;
};

}  // namespace orbita::sim
