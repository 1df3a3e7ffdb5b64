#include "orbita/sph/simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/sph/external.hpp"

namespace orbita::sph {

namespace {
SphOptions with_dim(SphOptions o, int dim) {
  o.dim = dim;
  return o;
}
}  // namespace

Simulation::Simulation(SphOptions options, InitialConditions ic)
    : hydro_(make_hydro(with_dim(options, ic.dim), ic.box)),
      integrator_(*hydro_),
      gas_(std::move(ic.gas)) {
  if (gas_.size() == 0) throw InputError("SPH setup produced no particles");
  integrator_.initialise(gas_);
  dt_next_ = integrator_.block_dt(gas_);
}

double Simulation::step(double t_max) {
  double dt = dt_next_;
  if (!(dt > 0) || !std::isfinite(dt))
    throw RunError("SPH time step is not positive and finite (dt = " + std::to_string(dt) + ")");
  // Land exactly on t_max; avoid a sliver step by splitting the remainder when close.
  const double left = t_max - time_;
  if (left <= 0) return 0.0;
  if (dt >= left)
    dt = left;
  else if (dt > 0.5 * left)
    dt = 0.5 * left;
  integrator_.step(gas_, dt);
  time_ = (dt == left) ? t_max : time_ + dt;
  ++steps_;
  dt_next_ = integrator_.block_dt(gas_);
  for (std::size_t i = 0; i < gas_.size(); i += 97)
    if (!std::isfinite(gas_.x[i]) || !std::isfinite(gas_.u[i]))
      throw RunError("SPH state became non-finite at t = " + std::to_string(time_));
  return dt;
}

void Simulation::run_to(double t_end) {
  while (time_ < t_end) step(t_end);
}

Conserved Simulation::conserved() const {
  Conserved c;
  const GasState& g = gas_;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 v(g.vx[i], g.vy[i], g.vz[i]);
    const Vec3 x(g.x[i], g.y[i], g.z[i]);
    c.kinetic += 0.5 * g.m[i] * v.squaredNorm();
    c.thermal += g.m[i] * g.u[i];
    c.momentum += g.m[i] * v;
    c.angular_momentum += g.m[i] * x.cross(v);
  }
  c.potential = external_potential_energy(options(), g);
  if (integrator_.coupling()) c.potential += integrator_.coupling()->potential_energy(g);
  return c;
}

void Simulation::set_coupling(Coupling* c) {
  integrator_.set_coupling(c);
  refresh();
}

void Simulation::refresh() {
  integrator_.refresh(gas_);
  dt_next_ = integrator_.block_dt(gas_);
}

void Simulation::set_clock(double t, double dt_next, std::uint64_t steps) {
  time_ = t;
  dt_next_ = dt_next;
  steps_ = steps;
}

}  // namespace orbita::sph
