// Integrator: shared evaluation, global leapfrog and Euler steps (individual steps:
// block_step.cpp).
#include "orbita/sph/integrator.hpp"

#include <algorithm>
#include <cmath>

#include "closing_kick.hpp"
#include "orbita/sph/external.hpp"

namespace orbita::sph {

void Integrator::evaluate(GasState& s) {
  hydro_.density(s);
  hydro_.forces(s);
  add_external_acceleration(hydro_.options(), s);
  if (coupling_) coupling_->add_forces(s);
}

void Integrator::initialise(GasState& s) {
  s.active.assign(s.size(), 1);
  if (hydro_.options().h_mode == HMode::global) {
    // The lecture's h = h0/<rho>^(1/d) needs <rho>: iterate it to a fixed point from the setup h.
    for (int k = 0; k < 4; ++k) {
      hydro_.density(s);
    }
  }
  for (std::size_t i = 0; i < s.size(); ++i) s.alpha[i] = hydro_.options().alpha;
  if (hydro_.options().av_switch != ViscositySwitch::none)
    for (std::size_t i = 0; i < s.size(); ++i) s.alpha[i] = hydro_.options().alpha_min;
  evaluate(s);
  s.divv_prev = s.divv;
  stable_steps(s, true);
}

void Integrator::refresh(GasState& s) {
  s.active.assign(s.size(), 1);
  evaluate(s);
  stable_steps(s, true);
}

void Integrator::stable_steps(GasState& s, bool separate_pass) {
  const std::size_t n = s.size();
  hydro_.particle_timesteps(s, work_);
  if (s.dt_stable.size() != n) s.dt_stable.assign(n, INFINITY);
  for (std::size_t i = 0; i < n; ++i)
    if (s.active[i]) s.dt_stable[i] = work_[i];
  if (!hydro_.options().individual_timesteps) return;
  // Saitoh & Makino (2009): dt_i <= 2^bin_difference dt_j for all neighbours j. cap_ keeps the
  // caps of the inactive neighbours, which block() uses to wake them. Within a block the caps
  // come from the force loop (one step late for the coupled forces); at the start (initialise,
  // refresh) from a separate pass over the fresh steps.
  if (separate_pass || hydro_.limiter_caps().size() != n)
    hydro_.limit_timesteps(s, std::ldexp(1.0, hydro_.options().bin_difference), cap_);
  else
    cap_ = hydro_.limiter_caps();
  for (std::size_t i = 0; i < n; ++i)
    if (s.active[i]) s.dt_stable[i] = std::min(s.dt_stable[i], cap_[i]);
}

double Integrator::block_dt(const GasState& s) const {
  if (!hydro_.options().individual_timesteps) {
    double dt = hydro_.timestep(s);
    if (coupling_) dt = std::min(dt, coupling_->timestep());
    return dt;
  }
  double lo = INFINITY, hi = 0;
  for (double d : s.dt_stable) lo = std::min(lo, d), hi = std::max(hi, d);
  return std::min(hi, std::ldexp(lo, hydro_.options().max_bins - 1));
}

void Integrator::drift(GasState& s, const std::vector<double>& vx, const std::vector<double>& vy,
                       const std::vector<double>& vz, double dt) {
  const Box& b = hydro_.box();
  const std::size_t n = s.size();
  // Evolved h integrates dh/dt = h div v / d; adaptive h uses the same as the predictor for the
  // Newton-Raphson solve (Price et al. 2018, sec. 2.3.3), which then needs ~1-2 iterations.
  const bool evolve_h = hydro_.options().h_mode != HMode::global;
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = b.wrap(0, s.x[i] + dt * vx[i]);
    s.y[i] = b.wrap(1, s.y[i] + dt * vy[i]);
    s.z[i] = b.wrap(2, s.z[i] + dt * vz[i]);
    if (evolve_h) s.h[i] *= std::exp(dt * s.dhdt[i] / s.h[i]);  // dh/dt = h div v / d, exactly
  }
}

void Integrator::step(GasState& s, double dt) {
  const SphOptions& o = hydro_.options();
  if (o.integrator == IntegratorType::euler) return euler_step(s, dt);
  if (o.individual_timesteps) return block(s, dt);
  global_step(s, dt);
}

void Integrator::euler_step(GasState& s, double dt) {
  const std::size_t n = s.size();
  const bool evolve_u = hydro_.options().eos.evolves_u();
  s.active.assign(n, 1);
  // Forward Euler with the derivatives of the step start (already computed).
  for (std::size_t i = 0; i < n; ++i) {
    s.vhx[i] = s.vx[i];
    s.vhy[i] = s.vy[i];
    s.vhz[i] = s.vz[i];
  }
  drift(s, s.vhx, s.vhy, s.vhz, dt);
  if (coupling_) {
    coupling_->drift(dt);
    coupling_->kick(dt);
  }
  for (std::size_t i = 0; i < n; ++i) {
    s.vx[i] += dt * s.ax[i];
    s.vy[i] += dt * s.ay[i];
    s.vz[i] += dt * s.az[i];
    if (evolve_u) s.u[i] += dt * s.dudt[i];
  }
  evaluate(s);
  hydro_.update_viscosity(s, dt);
  stable_steps(s, false);
  ++substeps_;
  particle_updates_ += n;
}

void Integrator::global_step(GasState& s, double dt) {
  const std::size_t n = s.size();
  const bool evolve_u = hydro_.options().eos.evolves_u();
  s.active.assign(n, 1);
  const double hdt = 0.5 * dt;
  for (std::size_t i = 0; i < n; ++i) {
    s.vhx[i] = s.vx[i] + hdt * s.ax[i];
    s.vhy[i] = s.vy[i] + hdt * s.ay[i];
    s.vhz[i] = s.vz[i] + hdt * s.az[i];
    s.uh[i] = evolve_u ? s.u[i] + hdt * s.dudt[i] : s.u[i];
  }
  if (coupling_) coupling_->kick(hdt);
  drift(s, s.vhx, s.vhy, s.vhz, dt);
  if (coupling_) coupling_->drift(dt);
  // Predictor for the velocity- and energy-dependent terms at the end of the step.
  for (std::size_t i = 0; i < n; ++i) {
    s.vx[i] = s.vhx[i] + hdt * s.ax[i];
    s.vy[i] = s.vhy[i] + hdt * s.ay[i];
    s.vz[i] = s.vhz[i] + hdt * s.az[i];
    if (evolve_u) s.u[i] = s.uh[i] + hdt * s.dudt[i];
  }
  evaluate(s);  // permutes s into tree order: vh*, uh travel with it
  const Eos& eos = hydro_.options().eos;
  for (std::size_t i = 0; i < n; ++i) detail::closing_kick(s, i, hdt, evolve_u, eos);
  if (coupling_) coupling_->kick(hdt);
  hydro_.update_viscosity(s, dt);
  stable_steps(s, false);
  ++substeps_;
  particle_updates_ += n;
}

}  // namespace orbita::sph
