// The gas driver's time steps: the first evaluation, the stable steps with the neighbour limiter,
// and the length of the next step or block.
#include <algorithm>
#include <cmath>

#include "distributed/distribution.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {

void GasSystem::initialise() {
  const sph::SphOptions& o = hydro_->options();
  gas_.active.assign(gas_.size(), 1);
  coll_->active.assign(coll_->size(), 1);
  // The lecture's h = h0/<rho>^(1/d) needs <rho>: iterated to a fixed point from the setup's h.
  if (o.h_mode == sph::HMode::global && gas_.size() > 0)
    for (int k = 0; k < 4; ++k) hydro_->density(gas_);
  // Per-particle alpha only when a switch evolves it (from alpha_min); without, every particle
  // has o.alpha and GasState::alpha stays empty.
  if (o.av_switch != sph::ViscositySwitch::none) {
    gas_.alpha.assign(gas_.size(), o.alpha_min);
  } else {
    gas_.alpha.clear();
    gas_.alpha.shrink_to_fit();
  }
  if (!o.gravity_zeta) {  // the density pass sizes it when used
    gas_.zeta.clear();
    gas_.zeta.shrink_to_fit();
  }
  evaluate();
  gas_.divv_prev = gas_.divv;
  stable_steps(true);
}

void GasSystem::refresh() {
  gas_.active.assign(gas_.size(), 1);
  coll_->active.assign(coll_->size(), 1);
  evaluate();
  stable_steps(true);
}

void GasSystem::stable_steps(bool separate_pass) {
  const sph::SphOptions& o = hydro_->options();
  const std::size_t n = gas_.size();
  coll_->update_steps();
  if (n == 0 && !dist_) return;
  hydro_->particle_timesteps(gas_, work_);
  if (gas_.dt_stable.size() != n) gas_.dt_stable.assign(n, INFINITY);
  for (std::size_t i = 0; i < n; ++i)
    if (gas_.active[i]) gas_.dt_stable[i] = work_[i];
  release(work_);  // not held through the next evaluation (the memory peak)
  if (o.integrator.individual_timesteps) {
    // Saitoh & Makino (2009): dt_i <= 2^bin_difference dt_j for all neighbours j. cap_ keeps
    // the caps of the inactive neighbours, which the block uses to wake them. Within a block the
    // caps come from the force loop (one step late for the operators' forces); at the start
    // (initialise, refresh) from a separate pass over the fresh steps. On several ranks both
    // include the caps other ranks found for this rank's particles (distribution.hpp).
    const double factor = std::ldexp(1.0, o.integrator.bin_difference);
    if (dist_) {
      caps_from_forces_ = false;
      if (separate_pass || dist_->force_caps().size() != n)
        dist_->limiter_pass(gas_, *hydro_, factor, cap_);  // permutes gas_ (n is unchanged)
      else
        cap_ = dist_->force_caps();
    } else {
      caps_from_forces_ = !separate_pass && hydro_->limiter_caps().size() == n;
      if (caps_from_forces_)
        release(cap_);  // read in place until the next evaluation (no copy)
      else
        hydro_->limit_timesteps(gas_, factor, cap_);
    }
    const std::vector<double>& cap = limiter_caps();
    for (std::size_t i = 0; i < n; ++i)
      if (gas_.active[i]) gas_.dt_stable[i] = std::min(gas_.dt_stable[i], cap[i]);
  }
  if (dist_) reduce_next_step();  // the block or step length, reduced once here
}

// block_dt() of every rank's particles (the rules of the one-rank block_dt()), kept in dt_all_.
void GasSystem::reduce_next_step() {
  const sph::SphOptions& o = hydro_->options();
  if (!o.integrator.individual_timesteps) {
    const double dt = gas_.size() > 0 ? hydro_->timestep(gas_) : INFINITY;
    dt_all_ = std::min({dist_->comm().min(dt), operator_timestep(), coll_->min_step()});
    return;
  }
  // The collisionless particles are the same on every rank (replicated).
  double lo = coll_->min_step(), hi = coll_->empty() ? 0.0 : coll_->max_step();
  for (double d : gas_.dt_stable) lo = std::min(lo, d), hi = std::max(hi, d);
  lo = dist_->comm().min(lo);
  hi = dist_->comm().max(hi);
  dt_all_ = std::min(hi, std::ldexp(lo, o.integrator.max_bins - 1));
}

const std::vector<double>& GasSystem::limiter_caps() const {
  return caps_from_forces_ ? hydro_->limiter_caps() : cap_;
}

void GasSystem::release(std::vector<double>& scratch) {
  scratch.clear();
  scratch.shrink_to_fit();
}

double GasSystem::operator_timestep() const {
  double dt = INFINITY;
  for (const auto& op : operators_) dt = std::min(dt, op->timestep());
  return dist_ ? dist_->comm().min(dt) : dt;
}

double GasSystem::block_dt() const {
  const sph::SphOptions& o = hydro_->options();
  if (dist_) return dt_all_;  // global steps (distribution.hpp), reduced in stable_steps()
  const double coll_lo = coll_->min_step();
  if (!o.integrator.individual_timesteps) {
    const double gas = gas_.size() > 0 ? hydro_->timestep(gas_) : INFINITY;
    return std::min({gas, operator_timestep(), coll_lo});
  }
  double lo = coll_lo, hi = coll_->empty() ? 0.0 : coll_->max_step();
  for (double d : gas_.dt_stable) lo = std::min(lo, d), hi = std::max(hi, d);
  return std::min(hi, std::ldexp(lo, o.integrator.max_bins - 1));
}

double GasSystem::next_dt() const {
  return split_ ? split_->fixed_step() : block_dt();
}

}  // namespace orbita::sim
