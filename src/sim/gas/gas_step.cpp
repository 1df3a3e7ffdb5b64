// The gas driver's global steps: leapfrog (kick-drift-kick) and forward Euler, and the gas
// intervals of the fixed-step composition (scheme in gas_system.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "distributed/distribution.hpp"
#include "kdk.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {

void GasSystem::evaluate() {
  if (dist_) {
    dist_->density_and_forces(gas_, *hydro_);  // with the other ranks' particles near ours
  } else if (gas_.size() > 0) {
    hydro_->density(gas_);  // permutes the gas into tree order: every array travels with it
    hydro_->forces(gas_);
  }
  coll_->zero_active_accelerations();
  for (auto& op : operators_) {
    auto t = hydro_->timers().scope(op->name());
    op->accelerate(gas_);
  }
  if (coll_->empty()) return;
  for (auto& op : operators_) op->accelerate(*coll_);
}

void GasSystem::kick_operators(double dt) {
  for (auto& op : operators_) op->kick(dt);
}

void GasSystem::drift_operators(double dt) {
  for (auto& op : operators_) op->drift(dt);
}

void GasSystem::advance(double dt) {
  const sph::SphOptions& o = hydro_->options();
  if (o.integrator.type == sph::IntegratorType::euler) return euler_step(dt);
  if (o.integrator.individual_timesteps) return block(dt);
  leapfrog_step(dt);
}

void GasSystem::leapfrog_step(double dt) {
  std::size_t n = gas_.size();
  const sph::SphOptions& o = hydro_->options();
  const bool evolve_u = o.eos.evolves_u(), evolve_h = o.h_mode != sph::HMode::global;
  const double hdt = 0.5 * dt;
  gas_.active.assign(n, 1);
  CollisionlessSet& c = *coll_;
  c.active.assign(c.size(), 1);
  {
    auto t = hydro_->timers().scope("kick");
    for (std::size_t i = 0; i < n; ++i) kdk::half_kick(gas_, i, hdt, evolve_u);
    for (std::size_t i = 0; i < c.size(); ++i) c.kick(i, hdt);
  }
  kick_operators(hdt);
  {
    auto t = hydro_->timers().scope("drift");
    for (std::size_t i = 0; i < n; ++i) kdk::drift(gas_, i, dt, hydro_->box(), evolve_h);
    c.drift_all(dt);
  }
  drift_operators(dt);
  {
    auto t = hydro_->timers().scope("predict");
    for (std::size_t i = 0; i < n; ++i) kdk::predict(gas_, i, hdt, evolve_u);
  }
  evaluate();
  n = gas_.size();  // on several ranks particles arrive and leave in evaluate()
  {
    auto t = hydro_->timers().scope("kick");
    for (std::size_t i = 0; i < n; ++i) kdk::closing_kick(gas_, i, hdt, evolve_u, o.eos);
    for (std::size_t i = 0; i < c.size(); ++i) c.kick(i, hdt);
  }
  kick_operators(hdt);
  hydro_->update_viscosity(gas_, dt);
  stable_steps(false);
  ++substeps_;
  particle_updates_ += n + (counts_replicated() ? c.size() : 0);
}

void GasSystem::euler_step(double dt) {
  std::size_t n = gas_.size();
  const sph::SphOptions& o = hydro_->options();
  const bool evolve_u = o.eos.evolves_u(), evolve_h = o.h_mode != sph::HMode::global;
  gas_.active.assign(n, 1);
  // Forward Euler with the derivatives of the step start (already computed): the drift uses the
  // velocities of the start, kept in v_h.
  {
    auto t = hydro_->timers().scope("drift");
    gas_.vhx = gas_.vx, gas_.vhy = gas_.vy, gas_.vhz = gas_.vz;
    for (std::size_t i = 0; i < n; ++i) kdk::drift(gas_, i, dt, hydro_->box(), evolve_h);
  }
  drift_operators(dt);
  kick_operators(dt);
  {
    auto t = hydro_->timers().scope("kick");
    for (std::size_t i = 0; i < n; ++i) kdk::euler_kick(gas_, i, dt, evolve_u);
  }
  evaluate();
  n = gas_.size();
  hydro_->update_viscosity(gas_, dt);
  stable_steps(false);
  ++substeps_;
  particle_updates_ += n;
}

void GasSystem::gas_interval(double T) {
  // Equal (blocks of) steps covering T exactly, each no longer than the gas allows.
  double left = T;
  while (left > 0) {
    double dt = block_dt();
    if (!(dt > 0) || !std::isfinite(dt))
      throw RunError(
          fmt::format("gas time step {} is not positive and finite at t = {}", dt, time_));
    const double k = std::ceil(left / dt - 1e-12);
    dt = left / std::max(k, 1.0);
    advance(dt);
    left = (k <= 1) ? 0.0 : left - dt;
  }
}

}  // namespace orbita::sim
