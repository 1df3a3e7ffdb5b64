// CoupledSystem time stepping (scheme in coupled_system.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/sim/coupling/coupled_system.hpp"

namespace orbita::sim::coupling {

double CoupledSystem::gas_dt() const {
  double dt = hydro_->timestep(gas_);
  if (cfg_.mode == PointMode::leapfrog) {
    // Points: the force criterion 0.25 sqrt(eps / |a|) with their softening length.
    const std::vector<double> eps = point_eps();
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const double a = points_.acc[k].norm();
      if (a > 0 && eps[k] > 0) dt = std::min(dt, hydro_->options().force_factor * std::sqrt(eps[k] / a));
    }
  }
  return dt;
}

double CoupledSystem::next_dt() const {
  return cfg_.mode == PointMode::wisdom_holman ? cfg_.nbody.dt : gas_dt();
}

void CoupledSystem::leapfrog(double dt) {
  sph::GasState& s = gas_;
  const std::size_t n = s.size();
  const bool evolve_u = hydro_->options().eos.evolves_u();
  const bool evolve_h = hydro_->options().h_mode != sph::HMode::global;
  const bool lf_points = cfg_.mode == PointMode::leapfrog;
  const double hdt = 0.5 * dt;
  for (std::size_t i = 0; i < n; ++i) {
    s.vhx[i] = s.vx[i] + hdt * s.ax[i];
    s.vhy[i] = s.vy[i] + hdt * s.ay[i];
    s.vhz[i] = s.vz[i] + hdt * s.az[i];
    s.uh[i] = evolve_u ? s.u[i] + hdt * s.dudt[i] : s.u[i];
    s.x[i] += dt * s.vhx[i];
    s.y[i] += dt * s.vhy[i];
    s.z[i] += dt * s.vhz[i];
    if (evolve_h) s.h[i] *= std::exp(dt * s.dhdt[i] / s.h[i]);
    // Predicted end-of-step v and u for the velocity-dependent terms.
    s.vx[i] = s.vhx[i] + hdt * s.ax[i];
    s.vy[i] = s.vhy[i] + hdt * s.ay[i];
    s.vz[i] = s.vhz[i] + hdt * s.az[i];
    if (evolve_u) s.u[i] = s.uh[i] + hdt * s.dudt[i];
  }
  if (lf_points)
    for (std::size_t k = 0; k < points_.size(); ++k) {
      points_.vel[k] += hdt * points_.acc[k];
      points_.pos[k] += dt * points_.vel[k];
    }
  evaluate();  // permutes the gas into tree order: vh*, uh travel with it
  const sph::Eos& eos = hydro_->options().eos;
  for (std::size_t i = 0; i < s.size(); ++i) {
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
  if (lf_points)
    for (std::size_t k = 0; k < points_.size(); ++k) points_.vel[k] += hdt * points_.acc[k];
  hydro_->update_viscosity(s, dt);
}

void CoupledSystem::gas_interval(double T) {
  double left = T;
  while (left > 0) {
    double dt = gas_dt();
    if (!(dt > 0) || !std::isfinite(dt))
      throw RunError("gas time step is not positive and finite at t = " + std::to_string(time_));
    // Equal sub-steps covering the interval exactly.
    const double k = std::ceil(left / dt - 1e-12);
    dt = left / std::max(k, 1.0);
    leapfrog(dt);
    left = (k <= 1) ? 0.0 : left - dt;
  }
}

void CoupledSystem::wh_step() {
  const double dt = cfg_.nbody.dt;
  gas_interval(0.5 * dt);
  {
    auto s = timers_.scope("bodies (WH)");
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
  double before = 0;
  for (double m : points_.mass) before += m;
  const std::size_t eaten = gravity::accrete_onto(gas_, points_, racc_, &spin_, cfg_.gravity.tree.G);
  double after = 0;
  for (double m : points_.mass) after += m;
  bool changed = eaten > 0;
  if (cfg_.sinks) {
    const std::string made = [&] {
      gravity::Sinks sk;
      sk.points = points_, sk.spin = spin_, sk.radius = racc_;
      std::string msg = gravity::create_sink(gas_, sk, cfg_.sink, next_sink_id_);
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
  if (gas_.size() == 0) throw RunError("all gas was accreted by t = " + std::to_string(time_));
  if (changed && cfg_.mode == PointMode::wisdom_holman && after != before) restart_wh();
  if (changed && cfg_.mode == PointMode::leapfrog) evaluate();
}

double CoupledSystem::step(double t_max) {
  double dt;
  if (cfg_.mode == PointMode::wisdom_holman) {
    dt = cfg_.nbody.dt;
    wh_step();
  } else {
    dt = gas_dt();
    if (!(dt > 0) || !std::isfinite(dt))
      throw RunError("time step is not positive and finite at t = " + std::to_string(time_));
    const double left = t_max - time_;
    if (left <= 0) return 0.0;
    if (dt >= left) dt = left;
    else if (dt > 0.5 * left) dt = 0.5 * left;
    leapfrog(dt);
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
