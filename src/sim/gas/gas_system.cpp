// The gas driver: construction from the physics, the top-level step and the diagnostics
// (the kick-drift-kick steps in gas_step.cpp and block_step.cpp).
#include "orbita/sim/gas_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "operators/accretion.hpp"
#include "operators/external_operator.hpp"
#include "operators/leapfrog_bodies.hpp"
#include "operators/self_gravity.hpp"
#include "operators/wh_bodies.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::sim {

namespace {

sph::SphOptions with_dim(sph::SphOptions o, int dim) {
  o.dim = dim;
  return o;
}

// Self-gravity and point masses need an open 3D box.
void check_box(const GasPhysics& p, const sph::InitialConditions& ic, std::size_t n_bodies) {
  const bool gravitating = (p.gravity && p.gravity->enabled) || n_bodies > 0;
  if (!gravitating) return;
  if (ic.dim != 3) throw InputError("self-gravity and point masses need a 3D setup");
  if (ic.box.any_periodic())
    throw InputError("self-gravity and point masses need an open (non-periodic) box");
}

// The bodies with their spins (none yet) and accretion radii: body 0's, then every other's.
BodySet make_bodies(PointMasses points, const std::optional<GravityOptions>& g) {
  BodySet b;
  b.points = std::move(points);
  b.spin.assign(b.size(), Vec3::Zero());
  b.accretion_radius.assign(b.size(), g ? g->planet_accretion_radius : 0.0);
  if (g && b.size() > 0) b.accretion_radius[0] = g->star_accretion_radius;
  return b;
}

}  // namespace

GasSystem::GasSystem(const GasPhysics& physics, sph::InitialConditions ic, PointMasses bodies,
                     std::vector<std::unique_ptr<Operator>> extra)
    : hydro_(sph::make_hydro(with_dim(physics.sph, ic.dim), ic.box)), gas_(std::move(ic.gas)) {
  if (gas_.size() == 0) throw InputError("SPH setup produced no particles");
  check_box(physics, ic, bodies.size());
  bodies_ = make_bodies(std::move(bodies), physics.gravity);
  if (physics.external.type != gravity::ExternalType::none)
    operators_.push_back(std::make_unique<ExternalOperator>(physics.external));
  if (physics.gravity) add_gravity_operators(physics);
  for (auto& op : extra) operators_.push_back(std::move(op));
  initialise();  // density, forces, operators, viscosity parameters, stable steps
}

// Self-gravity, the bodies' motion and accretion, in this order of evaluation.
void GasSystem::add_gravity_operators(const GasPhysics& physics) {
  const GravityOptions& g = *physics.gravity;
  PhaseTimers& timers = hydro_->timers();
  if (g.enabled)
    operators_.push_back(std::make_unique<SelfGravity>(g, hydro_->options(), gas_, timers));
  if (g.bodies == BodyMotion::wisdom_holman) {
    auto op = std::make_unique<WisdomHolmanBodies>(g, physics.nbody, bodies_, gas_, timers, time_);
    split_ = op.get();
    operators_.push_back(std::move(op));
  } else if (bodies_.size() > 0 || physics.sinks) {
    operators_.push_back(std::make_unique<LeapfrogBodies>(
        g, hydro_->options().integrator.force_factor, bodies_, timers));
  }
  if (bodies_.size() > 0 || physics.sinks) {
    auto op = std::make_unique<Accretion>(g.tree.G, physics.sinks, bodies_);
    ledger_ = &op->ledger();
    operators_.push_back(std::move(op));
  }
}

GasSystem::~GasSystem() = default;

const AccretionLedger* GasSystem::accretion_ledger() const {
  return ledger_;
}

double GasSystem::step(double t_max) {
  double dt;
  if (split_) {
    dt = split_->fixed_step();
    gas_interval(0.5 * dt);
    split_->split_step(gas_);
    gas_interval(0.5 * dt);
    time_ = split_->time();
  } else {
    dt = block_dt();
    if (!(dt > 0) || !std::isfinite(dt))
      throw RunError(
          fmt::format("gas time step {} is not positive and finite at t = {}", dt, time_));
    // Land exactly on t_max; avoid a sliver step by splitting the remainder when close.
    const double left = t_max - time_;
    if (left <= 0) return 0.0;
    if (dt >= left)
      dt = left;
    else if (dt > 0.5 * left)
      dt = 0.5 * left;
    advance(dt);
    time_ = (dt == left) ? t_max : time_ + dt;
  }
  ++steps_;
  after_step();
  check_finite();
  return dt;
}

void GasSystem::run_to(double t_end) {
  while (time_ < t_end) step(t_end);
}

void GasSystem::after_step() {
  Change c;
  for (auto& op : operators_) c |= op->after_step(gas_, time_, messages_);
  if (gas_.size() == 0) throw RunError(fmt::format("all gas was accreted by t = {}", time_));
  if (c.body_masses)
    for (auto& op : operators_) op->bodies_changed(time_);
  if (c.gas && !split_) refresh();
}

void GasSystem::check_finite() const {
  for (std::size_t i = 0; i < gas_.size(); i += 97)
    if (!std::isfinite(gas_.x[i]) || !std::isfinite(gas_.u[i]))
      throw RunError(fmt::format("gas state became non-finite at t = {}", time_));
}

Conserved GasSystem::conserved() const {
  Conserved c = kinematic_totals(gas_, bodies_);
  c.time = time_;
  c.dt = next_dt();
  for (const auto& op : operators_) op->add_potential(gas_, c);
  return c;
}

Domain GasSystem::domain() const {
  Domain d;
  const sph::Box& b = hydro_->box();
  d.dim = hydro_->options().dim;
  d.periodic = b.periodic;
  const double* x[3] = {gas_.x.data(), gas_.y.data(), gas_.z.data()};
  for (int a = 0; a < 3; ++a) {
    if (b.periodic[a]) {
      d.lo[a] = b.lo[a], d.hi[a] = b.hi[a];
      continue;
    }
    if (gas_.size() == 0) continue;
    const auto [lo, hi] = std::minmax_element(x[a], x[a] + gas_.size());
    d.lo[a] = *lo, d.hi[a] = *hi;
  }
  return d;
}

}  // namespace orbita::sim
