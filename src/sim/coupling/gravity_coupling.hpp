#pragma once
// The coupled model's gravity as an sph::Coupling, so that the gas is advanced by the SPH
// module's own integrator (sph::Integrator: global KDK leapfrog or individual block steps,
// Price et al. 2018, PASA 35, e031, sec. 2.3) and only the gravity lives here:
//   add_forces : self-gravity on the active gas (Barnes-Hut tree or direct sum, kernel softened,
//                with the grad-h term zeta/Omega of Price & Monaghan 2007, MNRAS 374, 1347,
//                eqs. 26-28); in leapfrog mode also gas <-> point forces (the gas side for the
//                active particles, the points from all gas, as they live on the smallest step)
//                and point <-> point forces (Plummer, larger softening of the pair).
//   kick/drift : leapfrog-mode points, v += dt a and x += dt v, called by the integrator around
//                each (sub)step, so a KDK step of the points is the gas's.
//   timestep   : leapfrog-mode points: C_force sqrt(eps_k / |a_k|) (Price et al. 2018, eq. 74
//                with the point's softening length).
//   potential_energy : self-gravity, gas-point and point-point energy of the current state,
//                computed on request (output times), not in every force evaluation.
// In Wisdom-Holman mode the bodies are not touched here (the WH map moves them and the
// gas-point forces are the mid-step kick of coupled_step.cpp); only self-gravity is added.
#include <cstdint>
#include <vector>

#include "by_id.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/core/timer.hpp"
#include "orbita/sph/coupling.hpp"
#include "orbita/sph/options.hpp"

namespace orbita::sim::coupling {

struct CouplingConfig;

class GravityCoupling final : public sph::Coupling {
 public:
  // All references must outlive this object (they are CoupledSystem members).
  GravityCoupling(const CouplingConfig& cfg, const sph::SphOptions& so, PointMasses& points,
                  const std::vector<double>& racc, PhaseTimers& timers);

  void add_forces(sph::GasState& gas) override;
  void kick(double dt) override;
  void drift(double dt) override;
  double timestep() const override;
  double potential_energy(const sph::GasState& gas) const override;

  // Softening length of each point: max(point_softening, accretion radius).
  std::vector<double> point_eps() const;
  // Forgets the stored grad-h factors (the gas was edited: all are recomputed next time).
  void reset() { zeta_store_.clear(); }
  // Checkpoint of the stored grad-h factors of the inactive particles' last evaluation, in the
  // order of `gas` (needed for a bit-identical restart with individual steps).
  std::vector<double> save_zeta(const sph::GasState& gas) const;
  void restore_zeta(const sph::GasState& gas, const std::vector<double>& zeta);

 private:
  bool leapfrog_points() const;
  bool grad_h() const;
  void self_gravity(sph::GasState& gas, const std::uint8_t* active);
  void point_forces(sph::GasState& gas, const std::uint8_t* active);

  const CouplingConfig& cfg_;
  const sph::SphOptions& so_;
  PointMasses& points_;
  const std::vector<double>& racc_;
  PhaseTimers& timers_;
  std::vector<double> gx_, gy_, gz_, zeta_;  // scratch (gas order of the last add_forces)
  ById zeta_store_;                          // zeta/Omega by particle id across re-orderings
};

}  // namespace orbita::sim::coupling
