// CoupledSystem: construction, force evaluation and energies (stepping in coupled_step.cpp).
#include "orbita/sim/coupling/coupled_system.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/sph/external.hpp"
#include "grad_h.hpp"

namespace orbita::sim::coupling {

namespace {
sph::SphOptions with_dim(sph::SphOptions o, int dim) {
  o.dim = dim;
  return o;
}
}  // namespace

CoupledSystem::CoupledSystem(const sph::SphOptions& o, sph::InitialConditions ic,
                             CouplingConfig c, PointMasses points)
    : hydro_(sph::make_hydro(with_dim(o, ic.dim), ic.box)),
      cfg_(std::move(c)),
      gas_(std::move(ic.gas)),
      points_(std::move(points)) {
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
    if (cfg_.nbody.integrator != nbody::IntegratorKind::wh || cfg_.nbody.splitting != nbody::Splitting::dkd)
      throw InputError("gas + bodies: [nbody] integrator must be \"wh\" with splitting \"dkd\"");
    if (!(cfg_.nbody.dt > 0)) throw InputError("gas + bodies: [nbody] dt must be positive");
    if (points_.size() == 0) throw InputError("gas + bodies: the scene has no [[bodies]]");
    restart_wh();
  }
  const sph::SphOptions& so = hydro_->options();
  if (so.h_mode == sph::HMode::global)
    for (int k = 0; k < 4; ++k) hydro_->density(gas_);
  for (std::size_t i = 0; i < gas_.size(); ++i)
    gas_.alpha[i] = so.av_switch != sph::ViscositySwitch::none ? so.alpha_min : so.alpha;
  evaluate();
  gas_.divv_prev = gas_.divv;
}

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
                                   cfg_.gravity.tree, go, gravity::PointOutput{acc.data(), nullptr});
    if (!cfg_.gas_on_points) acc.assign(b.size(), Vec3::Zero());  // passive disc: exact zeros
  });
}

std::vector<double> CoupledSystem::point_eps() const {
  std::vector<double> eps(points_.size(), cfg_.gravity.point_softening);
  for (std::size_t k = 0; k < eps.size(); ++k) eps[k] = std::max(eps[k], racc_[k]);
  return eps;
}

void CoupledSystem::self_gravity() {
  if (!cfg_.gravity.enabled) {
    phi_.assign(gas_.size(), 0.0);
    return;
  }
  // grad-h term only where h is tied to rho by h = eta (m/rho)^(1/3).
  const bool grad_h = cfg_.gravity.tree.grad_h && cfg_.gravity.tree.softening == gravity::Softening::kernel &&
                      hydro_->options().h_mode == sph::HMode::adaptive;
  if (grad_h) {
    auto t = timers_.scope("grad-h zeta");
    grad_h_zeta(gas_, hydro_->options().kernel, zeta_);
  }
  const auto gv = gravity::GasView::of(gas_.x, gas_.y, gas_.z, gas_.m, gas_.h, grad_h ? &zeta_ : nullptr);
  auto t = timers_.scope("self-gravity");
  const auto out = gravity::GasOutput::of(gas_.size(), gx_, gy_, gz_, &phi_);
  if (cfg_.gravity.method == GravityMethod::tree)
    gravity::tree_accelerations(gv, cfg_.gravity.tree, out);
  else
    gravity::direct_accelerations(gv, gv, cfg_.gravity.tree, out);
  for (std::size_t i = 0; i < gas_.size(); ++i) {
    gas_.ax[i] += gx_[i];
    gas_.ay[i] += gy_[i];
    gas_.az[i] += gz_[i];
  }
}

void CoupledSystem::point_forces() {
  const std::size_t np = points_.size();
  for (auto& a : points_.acc) a = Vec3::Zero();
  if (np == 0) return;
  const std::vector<double> eps = point_eps();
  const auto gv = gravity::GasView::of(gas_.x, gas_.y, gas_.z, gas_.m, gas_.h);
  const gravity::GasOutput go{gas_.ax.data(), gas_.ay.data(), gas_.az.data(), nullptr};
  gravity::point_mass_gas_forces(gv, gravity::PointView::of(points_.pos, points_.mass, &eps),
                                 cfg_.gravity.tree, go, gravity::PointOutput{points_.acc.data(), nullptr});
  // Point-point: Plummer softening by the larger of the two softening lengths.
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = i + 1; j < np; ++j) {
      const Vec3 d = points_.pos[j] - points_.pos[i];
      const double e = std::max(eps[i], eps[j]), r2 = d.squaredNorm() + e * e;
      const Vec3 f = d / (r2 * std::sqrt(r2));
      points_.acc[i] += points_.mass[j] * f;
      points_.acc[j] -= points_.mass[i] * f;
    }
}

void CoupledSystem::evaluate() {
  {
    auto s = timers_.scope("density");
    hydro_->density(gas_);
  }
  {
    auto s = timers_.scope("hydro forces");
    hydro_->forces(gas_);
  }
  sph::add_external_acceleration(hydro_->options(), gas_);
  self_gravity();
  if (cfg_.mode == PointMode::leapfrog) point_forces();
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
  E.potential = sph::external_potential_energy(hydro_->options(), g);
  if (cfg_.gravity.enabled) E.potential += gravity::potential_energy(
      gravity::GasView::of(g.x, g.y, g.z, g.m, g.h), phi_.data());
  const std::size_t np = points_.size();
  if (np == 0) return E;
  const bool wh = cfg_.mode == PointMode::wisdom_holman;
  const std::vector<double> eps = wh ? std::vector<double>(np, cfg_.gravity.point_softening) : point_eps();
  std::vector<double> sx(g.size()), sy(g.size()), sz(g.size());
  std::vector<Vec3> pacc(np, Vec3::Zero());
  E.potential += gravity::point_mass_gas_forces(
      gravity::GasView::of(g.x, g.y, g.z, g.m, g.h), gravity::PointView::of(points_.pos, points_.mass, &eps),
      cfg_.gravity.tree, gravity::GasOutput{sx.data(), sy.data(), sz.data(), nullptr},
      gravity::PointOutput{pacc.data(), nullptr});
  for (std::size_t i = 0; i < np; ++i) {
    E.kinetic += 0.5 * points_.mass[i] * points_.vel[i].squaredNorm();
    E.momentum += points_.mass[i] * points_.vel[i];
    E.angular_momentum += points_.mass[i] * points_.pos[i].cross(points_.vel[i]) + spin_[i];
    for (std::size_t j = i + 1; j < np; ++j) {
      const double e = wh ? 0.0 : std::max(eps[i], eps[j]);
      E.potential -= points_.mass[i] * points_.mass[j] /
                     std::sqrt((points_.pos[j] - points_.pos[i]).squaredNorm() + e * e);
    }
  }
  return E;
}

}  // namespace orbita::sim::coupling
