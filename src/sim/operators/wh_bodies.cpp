#include "wh_bodies.hpp"

#include <cmath>

#include "body_potential.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::sim {

WisdomHolmanBodies::WisdomHolmanBodies(const GravityOptions& g,
                                       const std::optional<nbody::Options>& nbody, BodySet& bodies,
                                       sph::GasState& gas, PhaseTimers& timers, double t0,
                                       const par::Comm* comm)
    : opt_(g),
      nbody_(nbody.value_or(nbody::Options{})),
      bodies_(bodies),
      gas_(gas),
      timers_(timers),
      comm_(comm) {
  if (nbody_.integrator != nbody::IntegratorKind::wh || nbody_.splitting != nbody::Splitting::dkd)
    throw InputError("gas + bodies: [nbody] integrator must be \"wh\" with splitting \"dkd\"");
  if (!(nbody_.dt > 0)) throw InputError("gas + bodies: [nbody] dt must be positive");
  if (bodies_.size() == 0) throw InputError("gas + bodies: the scene has no [[bodies]]");
  restart(t0);
}

void WisdomHolmanBodies::restart(double t) {
  wh_ = nbody::make_integrator(nbody_);
  wh_->init(bodies_.points, t);
  // The bodies' kick from the gas: gas-body forces at the mid-step positions of both, the gas's
  // share kept in pg* and applied by split_step (same instant, equal and opposite).
  wh_->set_external_force([this](const PointMasses& b, std::vector<Vec3>& acc) {
    const std::size_t n = gas_.size();
    pgx_.assign(n, 0.0), pgy_.assign(n, 0.0), pgz_.assign(n, 0.0);
    acc.assign(b.size(), Vec3::Zero());
    std::vector<double> eps(b.size(), opt_.point_softening);
    const auto gv = gravity::GasView::of(gas_.x, gas_.y, gas_.z, gas_.m, gas_.h);
    const gravity::GasOutput go{pgx_.data(), pgy_.data(), pgz_.data(), nullptr};
    gravity::point_mass_gas_forces(gv, gravity::PointView::of(b.pos, b.mass, &eps), opt_.tree, go,
                                   gravity::PointOutput{acc.data(), nullptr});
    if (!opt_.gas_on_points) acc.assign(b.size(), Vec3::Zero());  // passive disc: exact zeros
    if (comm_ && comm_->size() > 1) comm_->sum_ordered({acc.data()->data(), 3 * acc.size()});
  });
}

void WisdomHolmanBodies::split_step(sph::GasState& gas) {
  const double dt = nbody_.dt;
  {
    auto s = timers_.scope("bodies (WH)");
    pgx_.assign(gas.size(), 0.0), pgy_.assign(gas.size(), 0.0), pgz_.assign(gas.size(), 0.0);
    wh_->step();  // calls the external force once, at mid-step (DKD), filling pg*
  }
  for (std::size_t i = 0; i < gas.size(); ++i) {
    gas.vx[i] += dt * pgx_[i];
    gas.vy[i] += dt * pgy_[i];
    gas.vz[i] += dt * pgz_[i];
  }
  bodies_.points = wh_->synchronised();
}

void WisdomHolmanBodies::add_potential(const sph::GasState& g, Conserved& c) const {
  const std::vector<double> eps(bodies_.size(), opt_.point_softening);
  const bool pairs = !comm_ || comm_->root();  // the body-body terms once over the ranks
  c.potential += body_potential(g, bodies_.points, eps, opt_.tree, false, pairs);
}

void WisdomHolmanBodies::save(State& st) const {
  for (const auto& [name, a] : wh_->save()) st["wh_" + name] = a;
}

void WisdomHolmanBodies::restore(const State& st) {
  restart(0.0);
  std::map<std::string, std::vector<double>> w;
  for (const auto& [key, a] : st)
    if (key.rfind("wh_", 0) == 0) w[key.substr(3)] = a;
  wh_->restore(w, bodies_.points);
}

}  // namespace orbita::sim
