// The gas driver: construction from the physics, the top-level step and the diagnostics
// (the kick-drift-kick steps in gas_step.cpp and block_step.cpp).
#include "orbita/sim/gas_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "distributed/distribution.hpp"
#include "operators/accretion.hpp"
#include "operators/external_operator.hpp"
#include "operators/leapfrog_bodies.hpp"
#include "operators/self_gravity.hpp"
#include "operators/wh_bodies.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::sim {

namespace {

// The hydro's options: the setup's dimension, and the grad-h gravity term in the density pass
// when self-gravity takes it.
sph::SphOptions hydro_options(const GasPhysics& p, int dim) {
  sph::SphOptions o = p.sph;
  o.dim = dim;
  o.gravity_zeta = p.gravity && wants_gravity_zeta(*p.gravity, o);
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

// What collisionless particles need: self-gravity and leapfrog; point masses with them are not
// coupled yet.
void check_collisionless(const GasPhysics& p, const CollisionlessSet& c, std::size_t n_bodies) {
  if (c.empty()) return;
  if (!p.gravity || !p.gravity->enabled)
    throw InputError("collisionless particles (dark matter, stars) need [gravity] enabled = true");
  if (p.sph.integrator.type == sph::IntegratorType::euler)
    throw InputError("collisionless particles need [integrator] type = \"leapfrog\"");
  if (n_bodies > 0)
    throw InputError(
        "point masses ([[bodies]]) with collisionless particles are not supported yet");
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
                     std::vector<std::unique_ptr<Operator>> extra,
                     std::shared_ptr<const par::Comm> comm)
    : hydro_(sph::make_hydro(hydro_options(physics, ic.dim), ic.box)),
      gas_(std::move(ic.gas)),
      coll_(std::make_unique<CollisionlessSet>(CollisionlessSet::from(
          ic.dark_matter, ic.stars, physics.gravity ? physics.gravity->step_accuracy : 0.025))) {
  if (gas_.size() == 0 && coll_->empty()) throw InputError("the setup produced no particles");
  check_box(physics, ic, bodies.size() + coll_->size());
  if (comm && comm->size() > 1) {
    dist::check_distributable(physics, coll_->size());
    if (!extra.empty()) throw InputError("extra operators cannot run on several MPI ranks yet");
    dist_ = std::make_unique<dist::Distribution>(std::move(comm), ic.box, ic.dim,
                                                 physics.sph.integrator.individual_timesteps,
                                                 physics.parallel);
    dist_->keep_share(gas_);
  }
  check_collisionless(physics, *coll_, bodies.size());
  bodies_ = make_bodies(std::move(bodies), physics.gravity);
  if (!physics.external.empty())
    operators_.push_back(
        std::make_unique<ExternalOperator>(physics.external, coll_.get(), counts_replicated()));
  if (physics.gravity) add_gravity_operators(physics);
  for (auto& op : extra) operators_.push_back(std::move(op));
  initialise();  // density, forces, operators, viscosity parameters, stable steps
}

// Self-gravity, the bodies' motion and accretion, in this order of evaluation.
void GasSystem::add_gravity_operators(const GasPhysics& physics) {
  const GravityOptions& g = *physics.gravity;
  PhaseTimers& timers = hydro_->timers();
  if (g.enabled)
    operators_.push_back(std::make_unique<SelfGravity>(g, hydro_->options(), gas_, coll_.get(),
                                                       timers, dist_ ? &dist_->comm() : nullptr));
  if (g.bodies == BodyMotion::wisdom_holman) {
    auto op = std::make_unique<WisdomHolmanBodies>(g, physics.nbody, bodies_, gas_, timers, time_,
                                                   dist_ ? &dist_->comm() : nullptr);
    split_ = op.get();
    operators_.push_back(std::move(op));
  } else if (bodies_.size() > 0 || physics.sinks) {
    operators_.push_back(
        std::make_unique<LeapfrogBodies>(g, hydro_->options().integrator.force_factor, bodies_,
                                         timers, dist_ ? &dist_->comm() : nullptr));
  }
  if (bodies_.size() > 0 || physics.sinks) {
    auto op = std::make_unique<Accretion>(g.tree.G, physics.sinks, bodies_,
                                          dist_ ? &dist_->comm() : nullptr);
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

std::string GasSystem::operators_ranks_summary() const {
  std::string out;
  for (const auto& op : operators_) {
    const std::string line = op->ranks_summary();
    if (!line.empty()) out += (out.empty() ? "" : "\n") + line;
  }
  return out;
}

void GasSystem::run_to(double t_end) {
  while (time_ < t_end) step(t_end);
}

void GasSystem::after_step() {
  Change c;
  for (auto& op : operators_) c |= op->after_step(gas_, time_, messages_);
  if (gas_.size() == 0 && coll_->empty() && !dist_)
    throw RunError(fmt::format("all gas was accreted by t = {}", time_));
  if (c.body_masses)
    for (auto& op : operators_) op->bodies_changed(time_);
  if (c.gas && !split_) refresh();
}

void GasSystem::check_finite() const {
  for (std::size_t i = 0; i < gas_.size(); i += 97)
    if (!std::isfinite(gas_.x[i]) || !std::isfinite(gas_.u[i]))
      throw RunError(fmt::format("gas state became non-finite at t = {}", time_));
  const CollisionlessParticles& p = coll_->p;
  for (std::size_t i = 0; i < p.size(); i += 97)
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.vx[i]))
      throw RunError(fmt::format("collisionless particles became non-finite at t = {}", time_));
}

bool GasSystem::counts_replicated() const {
  return !dist_ || dist_->comm().root();
}

Conserved GasSystem::conserved() const {
  // On several ranks every rank holds the same bodies and collisionless particles: rank 0
  // counts them.
  Conserved c = kinematic_totals(gas_, counts_replicated() ? bodies_ : BodySet{});
  const CollisionlessParticles& p = coll_->p;
  const std::size_t n_coll = counts_replicated() ? p.size() : 0;
  for (std::size_t i = 0; i < n_coll; ++i) {
    const Vec3 x(p.x[i], p.y[i], p.z[i]), v(p.vx[i], p.vy[i], p.vz[i]);
    c.kinetic += 0.5 * p.m[i] * v.squaredNorm();
    c.mass += p.m[i];
    c.momentum += p.m[i] * v;
    c.angular_momentum += p.m[i] * x.cross(v);
  }
  c.time = time_;
  c.dt = next_dt();
  std::fill(coll_->p.phi.begin(), coll_->p.phi.end(), 0.0);  // the operators add theirs
  for (const auto& op : operators_) op->add_potential(gas_, c);
  if (dist_) {  // the sums of every rank, in rank order
    double v[10] = {c.kinetic,
                    c.potential,
                    c.thermal,
                    c.mass,
                    c.momentum.x(),
                    c.momentum.y(),
                    c.momentum.z(),
                    c.angular_momentum.x(),
                    c.angular_momentum.y(),
                    c.angular_momentum.z()};
    dist_->comm().sum_ordered(v);
    c.kinetic = v[0], c.potential = v[1], c.thermal = v[2], c.mass = v[3];
    c.momentum = {v[4], v[5], v[6]};
    c.angular_momentum = {v[7], v[8], v[9]};
  }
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
    const std::vector<double>* cx[3] = {&coll_->p.x, &coll_->p.y, &coll_->p.z};
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < gas_.size(); ++i)
      lo = std::min(lo, x[a][i]), hi = std::max(hi, x[a][i]);
    for (double v : *cx[a]) lo = std::min(lo, v), hi = std::max(hi, v);
    if (dist_) lo = -dist_->comm().max(-lo), hi = dist_->comm().max(hi);
    if (lo <= hi) d.lo[a] = lo, d.hi[a] = hi;
  }
  return d;
}

}  // namespace orbita::sim
