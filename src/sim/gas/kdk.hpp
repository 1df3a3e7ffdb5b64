#pragma once
// The per-particle operations of the kick-drift-kick step, shared by the global and the
// individual (block) steps of the gas driver. v_h, u_h are the half-step velocity and energy.
#include <cmath>
#include <cstddef>

#include "orbita/sph/box.hpp"
#include "orbita/sph/eos.hpp"
#include "orbita/sph/gas_state.hpp"

namespace orbita::sim::kdk {

// Opening half kick of a step of length 2 hdt: v_h = v + hdt a, u_h = u + hdt du/dt.
inline void half_kick(sph::GasState& s, std::size_t i, double hdt, bool evolve_u) {
  s.vhx[i] = s.vx[i] + hdt * s.ax[i];
  s.vhy[i] = s.vy[i] + hdt * s.ay[i];
  s.vhz[i] = s.vz[i] + hdt * s.az[i];
  s.uh[i] = evolve_u ? s.u[i] + hdt * s.dudt[i] : s.u[i];
}

// Shortens an opening half kick by `back` (a step cut short: its half kick is that of the
// shorter step, so the step stays a symmetric kick-drift-kick over its actual length).
inline void half_kick_back(sph::GasState& s, std::size_t i, double back, bool evolve_u) {
  s.vhx[i] -= back * s.ax[i];
  s.vhy[i] -= back * s.ay[i];
  s.vhz[i] -= back * s.az[i];
  if (evolve_u) s.uh[i] -= back * s.dudt[i];
}

// x += dt v_h (wrapped on periodic axes); with evolve_h, h by dh/dt = h div v / d, integrated
// exactly (the evolved-h rule, and the predictor of the adaptive-h Newton-Raphson solve, which
// then needs ~1-2 iterations: Price et al. 2018, sec. 2.3.3).
inline void drift(sph::GasState& s, std::size_t i, double dt, const sph::Box& b, bool evolve_h) {
  s.x[i] = b.wrap(0, s.x[i] + dt * s.vhx[i]);
  s.y[i] = b.wrap(1, s.y[i] + dt * s.vhy[i]);
  s.z[i] = b.wrap(2, s.z[i] + dt * s.vhz[i]);
  if (evolve_h) s.h[i] *= std::exp(dt * s.dhdt[i] / s.h[i]);
}

// v = v_h + dtau a, u = u_h + dtau du/dt: the state a time dtau after mid-step, for the
// velocity- and energy-dependent terms (dtau = dt/2: the end of the step).
inline void predict(sph::GasState& s, std::size_t i, double dtau, bool evolve_u) {
  s.vx[i] = s.vhx[i] + dtau * s.ax[i];
  s.vy[i] = s.vhy[i] + dtau * s.ay[i];
  s.vz[i] = s.vhz[i] + dtau * s.az[i];
  if (evolve_u) s.u[i] = s.uh[i] + dtau * s.dudt[i];
}

// A particle not evaluated in a substep of length dt: rho by d rho/dt = -rho div v (the drifted
// h's rule, as rho ~ h^-d), then P, c_s and u from the equation of state.
inline void predict_density(sph::GasState& s, std::size_t i, double dt, const sph::Eos& eos) {
  s.rho[i] *= std::exp(-dt * s.divv[i]);
  const auto e = eos.evaluate(s.rho[i], s.u[i], s.x[i], s.y[i]);
  s.P[i] = e.P;
  s.cs[i] = e.c;
  s.u[i] = e.u;
}

// Closing half kick from the new derivatives: v = v_h + hdt a, u = u_h + hdt du/dt, then P, c_s
// from the corrected u (the forces used the predicted u) so that outputs are consistent.
inline void closing_kick(sph::GasState& s, std::size_t i, double hdt, bool evolve_u,
                         const sph::Eos& eos) {
  s.vx[i] = s.vhx[i] + hdt * s.ax[i];
  s.vy[i] = s.vhy[i] + hdt * s.ay[i];
  s.vz[i] = s.vhz[i] + hdt * s.az[i];
  if (evolve_u) {
    s.u[i] = s.uh[i] + hdt * s.dudt[i];
    const auto e = eos.evaluate(s.rho[i], s.u[i], s.x[i], s.y[i]);
    s.P[i] = e.P;
    s.cs[i] = e.c;
  }
}

// Forward Euler (the lecture): v += dt a, u += dt du/dt.
inline void euler_kick(sph::GasState& s, std::size_t i, double dt, bool evolve_u) {
  s.vx[i] += dt * s.ax[i];
  s.vy[i] += dt * s.ay[i];
  s.vz[i] += dt * s.az[i];
  if (evolve_u) s.u[i] += dt * s.dudt[i];
}

}  // namespace orbita::sim::kdk
