// CoupledSystem: construction and energies (stepping in coupled_step.cpp, gravity in
// gravity_coupling.cpp).
#include "orbita/sim/coupling/coupled_system.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "gravity_coupling.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/sph/external.hpp"

namespace orbita::sim::coupling {

namespace {
sph::SphOptions with_dim(sph::SphOptions o, int dim) {
  o.dim = dim;
  return o;
}
}  // namespace

CoupledSystem::CoupledSystem(const sph::SphOptions& o, sph::InitialConditions ic, CouplingConfig c,
                             PointMasses points)
    : hydro_(sph::make_hydro(with_dim(o, ic.dim), ic.box)),
      cfg_(std::move(c)),
      gas_(std::move(ic.gas)),
      points_(std::move(points)),
      integrator_(*hydro_) {
  if (gas_.size() == 0) throw InputError("SPH setup produced no particles");
  if (ic.dim != 3 && (cfg_.gravity.enabled || points_.size() > 0))
    throw InputError("self-gravity and point masses need a 3D setup");
  for (int a = 0; a < 3; ++a)
    if (ic.box.periodic[a] && (cfg_.gravity.enabled || points_.size() > 0))
      throw InputError("self-gravity and point masses need an open (non-periodic) box");
  spin_.assign(points_.size(), Vec3::Zero());
  racc_ = cfg_.accretion_radius;
  racc_.resize(points_.size(), 0.0);
  if (cfg_.mode == PointMode::wisdom_holman) {
    if (cfg_.nbody.integrator != nbody::IntegratorKind::wh ||
        cfg_.nbody.splitting != nbody::Splitting::dkd)
      throw InputError("gas + bodies: [nbody] integrator must be \"wh\" with splitting \"dkd\"");
    if (!(cfg_.nbody.dt > 0)) throw InputError("gas + bodies: [nbody] dt must be positive");
    if (points_.size() == 0) throw InputError("gas + bodies: the scene has no [[bodies]]");
    restart_wh();
  }
  coupling_ =
      std::make_unique<GravityCoupling>(cfg_, hydro_->options(), points_, racc_, hydro_->timers());
  integrator_.set_coupling(coupling_.get());
  integrator_.initialise(gas_);  // density, forces, gravity, viscosity parameters, stable steps
}

CoupledSystem::~CoupledSystem() = default;

void CoupledSystem::restart_wh() {
  wh_ = nbody::make_integrator(cfg_.nbody);
  wh_->init(points_, time_);
  // The bodies' kick from the gas: gas-point forces at the mid-step positions of both, the gas's
  // share stored in pg* and applied by wh_step() (same instant, equal and opposite).
  wh_->set_external_force([this](const PointMasses& b, std::vector<Vec3>& acc) {
    const std::size_t n = gas_.size();
    pgx_.assign(n, 0.0), pgy_.assign(n, 0.0), pgz_.assign(n, 0.0);
    acc.assign(b.size(), Vec3::Zero());
    std::vector<double> eps(b.size(), cfg_.gravity.point_softening);
    const auto gv = gravity::GasView::of(gas_.x, gas_.y, gas_.z, gas_.m, gas_.h);
    const gravity::GasOutput go{pgx_.data(), pgy_.data(), pgz_.data(), nullptr};
    gravity::point_mass_gas_forces(gv, gravity::PointView::of(b.pos, b.mass, &eps),
                                   cfg_.gravity.tree, go,
                                   gravity::PointOutput{acc.data(), nullptr});
    if (!cfg_.gas_on_points) acc.assign(b.size(), Vec3::Zero());  // passive disc: exact zeros
  });
}

Energies CoupledSystem::energies() const {
  Energies E;
  const sph::GasState& g = gas_;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 v(g.vx[i], g.vy[i], g.vz[i]), x(g.x[i], g.y[i], g.z[i]);
    E.kinetic += 0.5 * g.m[i] * v.squaredNorm();
    E.thermal += g.m[i] * g.u[i];
    E.momentum += g.m[i] * v;
    E.angular_momentum += g.m[i] * x.cross(v);
  }
  E.potential =
      sph::external_potential_energy(hydro_->options(), g) + coupling_->potential_energy(g);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    E.kinetic += 0.5 * points_.mass[i] * points_.vel[i].squaredNorm();
    E.momentum += points_.mass[i] * points_.vel[i];
    E.angular_momentum += points_.mass[i] * points_.pos[i].cross(points_.vel[i]) + spin_[i];
  }
  return E;
}

}  // namespace orbita::sim::coupling
