// CoupledSystem time stepping (scheme in coupled_system.hpp). The gas, and in leapfrog mode the
// points, are advanced by sph::Integrator with GravityCoupling attached.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "gravity_coupling.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/sim/coupling/coupled_system.hpp"

namespace orbita::sim::coupling {

namespace {

struct Totals {
  double M = 0;
  Vec3 L = Vec3::Zero();
};

// Total mass and angular momentum (gas, points and their spins) about the origin.
Totals totals(const sph::GasState& g, const PointMasses& p, const std::vector<Vec3>& spin) {
  Totals t;
  for (std::size_t i = 0; i < g.size(); ++i) {
    t.M += g.m[i];
    t.L += g.m[i] * Vec3(g.x[i], g.y[i], g.z[i]).cross(Vec3(g.vx[i], g.vy[i], g.vz[i]));
  }
  for (std::size_t k = 0; k < p.size(); ++k)
    t.M += p.mass[k], t.L += p.mass[k] * p.pos[k].cross(p.vel[k]) + spin[k];
  return t;
}

void check_dt(double dt, double t) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw RunError("gas time step is not positive and finite at t = " + std::to_string(t));
}
}  // namespace

double CoupledSystem::next_dt() const {
  return cfg_.mode == PointMode::wisdom_holman ? cfg_.nbody.dt : integrator_.block_dt(gas_);
}

void CoupledSystem::gas_interval(double T) {
  // Equal (blocks of) steps covering T exactly, each no longer than the integrator's block_dt.
  double left = T;
  while (left > 0) {
    double dt = integrator_.block_dt(gas_);
    check_dt(dt, time_);
    const double k = std::ceil(left / dt - 1e-12);
    dt = left / std::max(k, 1.0);
    integrator_.step(gas_, dt);
    left = (k <= 1) ? 0.0 : left - dt;
  }
}

void CoupledSystem::wh_step() {
  const double dt = cfg_.nbody.dt;
  gas_interval(0.5 * dt);
  {
    auto s = hydro_->timers().scope("bodies (WH)");
    pgx_.assign(gas_.size(), 0.0), pgy_.assign(gas_.size(), 0.0), pgz_.assign(gas_.size(), 0.0);
    wh_->step();  // calls the external force once, at mid-step (DKD), filling pg*
  }
  for (std::size_t i = 0; i < gas_.size(); ++i) {
    gas_.vx[i] += dt * pgx_[i];
    gas_.vy[i] += dt * pgy_[i];
    gas_.vz[i] += dt * pgz_[i];
  }
  gas_interval(0.5 * dt);
  points_ = wh_->synchronized();
  time_ = wh_->time();
}

void CoupledSystem::after_step() {
  // Accretion onto stars, planets and sinks inside their radii (mass, momentum, spin conserved).
  if (!points_.size() && !cfg_.sinks) return;
  const std::size_t n_before = gas_.size();
  const Totals t0 = totals(gas_, points_, spin_);
  double before = 0;
  for (double m : points_.mass) before += m;
  const std::size_t eaten = sim::accrete_onto(gas_, points_, racc_, &spin_, cfg_.gravity.tree.G);
  double after = 0;
  for (double m : points_.mass) after += m;
  bool changed = eaten > 0;
  if (cfg_.sinks) {
    const std::string made = [&] {
      sim::Sinks sk;
      sk.points = points_, sk.spin = spin_, sk.radius = racc_;
      std::string msg = sim::create_sink(gas_, sk, cfg_.sink, next_sink_id_);
      if (!msg.empty()) {
        points_ = std::move(sk.points), spin_ = std::move(sk.spin), racc_ = std::move(sk.radius);
        ++next_sink_id_;
      }
      return msg;
    }();
    if (!made.empty()) {
      messages_.push_back("t = " + std::to_string(time_) + ": " + made);
      changed = true;
    }
  }
  if (gas_.size() != n_before) {
    const Totals t1 = totals(gas_, points_, spin_);
    ++ledger_.events;
    ledger_.accreted += n_before - gas_.size();
    ledger_.max_mass_change = std::max(ledger_.max_mass_change, std::abs(t1.M - t0.M));
    ledger_.max_L_change = std::max(ledger_.max_L_change, (t1.L - t0.L).norm());
  }
  if (gas_.size() == 0) throw RunError("all gas was accreted by t = " + std::to_string(time_));
  if (changed && cfg_.mode == PointMode::wisdom_holman && after != before) restart_wh();
  if (changed && cfg_.mode == PointMode::leapfrog) integrator_.refresh(gas_);
}

double CoupledSystem::step(double t_max) {
  double dt;
  if (cfg_.mode == PointMode::wisdom_holman) {
    dt = cfg_.nbody.dt;
    wh_step();
  } else {
    dt = integrator_.block_dt(gas_);
    check_dt(dt, time_);
    const double left = t_max - time_;
    if (left <= 0) return 0.0;
    if (dt >= left)
      dt = left;
    else if (dt > 0.5 * left)
      dt = 0.5 * left;
    integrator_.step(gas_, dt);
    time_ = (dt == left) ? t_max : time_ + dt;
  }
  ++steps_;
  after_step();
  for (std::size_t i = 0; i < gas_.size(); i += 97)
    if (!std::isfinite(gas_.x[i]) || !std::isfinite(gas_.u[i]))
      throw RunError("gas state became non-finite at t = " + std::to_string(time_));
  return dt;
}

}  // namespace orbita::sim::coupling
