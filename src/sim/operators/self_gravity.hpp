#pragma once
// Self-gravity of the gas: Barnes-Hut tree or direct summation, softened by the SPH kernel, with
// the grad-h term zeta/Omega of Price & Monaghan (2007, MNRAS 374, 1347, eqs. 26-28) where h is
// tied to rho (adaptive h), so that the softened force is the exact gradient of the potential
// energy as h adapts. The potential energy is computed on request (output times), not in every
// force evaluation:
//   W = 1/2 sum_i m_i phi_i   (phi including the kernel self term).
#include <vector>

#include "by_id.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sim/operator.hpp"

namespace orbita::sim {

class SelfGravity final : public Operator {
 public:
  // `gas` is the driver's (its ids give the stored factors their particles).
  SelfGravity(const GravityOptions& g, const sph::SphOptions& so, const sph::GasState& gas,
              PhaseTimers& timers);
  const char* name() const override { return "self-gravity"; }
  void accelerate(sph::GasState& gas) override;
  void add_potential(const sph::GasState& gas, Conserved& c) const override;
  // The grad-h factors of the inactive particles' last evaluation, by id (needed for a
  // bit-identical restart with individual steps).
  void save(State& st) const override;
  void restore(const State& st) override;

 private:
  bool grad_h() const;

  GravityOptions opt_;
  sph::HMode h_mode_;
  const sph::GasState& gas_;
  PhaseTimers& timers_;
  std::vector<double> gx_, gy_, gz_, zeta_;  // scratch in the gas order of the last call
  ById zeta_store_;                          // zeta/Omega by particle id across re-orderings
};

}  // namespace orbita::sim
