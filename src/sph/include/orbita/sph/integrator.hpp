#pragma once
// Time integration of the SPH equations with a global step.
//   leapfrog (kick-drift-kick, Price et al. 2018, eqs. 68-72): half kick of v and u, drift x,
//     predict v and u to the end of the step for the velocity-dependent terms, recompute
//     density and forces, final half kick. Symplectic without dissipation.
//   euler (the lecture): x += v dt, v += a dt, u += du/dt dt with forces from the step start.
#include "orbita/sph/coupling.hpp"
#include "orbita/sph/gas_state.hpp"
#include "orbita/sph/hydro.hpp"

namespace orbita::sph {

class Integrator {
 public:
  explicit Integrator(Hydro& hydro) : hydro_(hydro) {}
  // Density, forces and external accelerations at the current state (call once before stepping).
  void initialise(GasState& s);
  void step(GasState& s, double dt);
  // Recomputes density and forces at the current state (after a coupling was attached or the
  // state was edited, e.g. particles removed by accretion).
  void refresh(GasState& s) { evaluate(s); }
  // Non-owning; nullptr detaches.
  void set_coupling(Coupling* c) { coupling_ = c; }
  Coupling* coupling() const { return coupling_; }

 private:
  void evaluate(GasState& s);
  void drift(GasState& s, const std::vector<double>& vx, const std::vector<double>& vy,
             const std::vector<double>& vz, double dt);
  Hydro& hydro_;
  Coupling* coupling_ = nullptr;
};

}  // namespace orbita::sph
