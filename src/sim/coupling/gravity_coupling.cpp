// GravityCoupling: the coupled model's self-gravity and point masses as an sph::Coupling
// (scheme in gravity_coupling.hpp).
#include "gravity_coupling.hpp"

#include <algorithm>
#include <cmath>

#include "grad_h.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/sim/coupling/coupled_system.hpp"

namespace orbita::sim::coupling {

namespace {

// The integrator's active flags, or nullptr when every particle is active (global steps).
const std::uint8_t* active_mask(const sph::GasState& gas) {
  if (gas.active.size() != gas.size()) return nullptr;
  for (const std::uint8_t a : gas.active)
    if (!a) return gas.active.data();
  return nullptr;
}

}  // namespace

GravityCoupling::GravityCoupling(const CouplingConfig& cfg, const sph::SphOptions& so,
                                 PointMasses& points, const std::vector<double>& racc,
                                 PhaseTimers& timers)
    : cfg_(cfg), so_(so), points_(points), racc_(racc), timers_(timers) {}

bool GravityCoupling::leapfrog_points() const {
  return cfg_.mode == PointMode::leapfrog;
}

// grad-h term only where h is tied to rho by h = eta (m/rho)^(1/3).
bool GravityCoupling::grad_h() const {
  return cfg_.gravity.enabled && cfg_.gravity.tree.grad_h &&
         cfg_.gravity.tree.softening == gravity::Softening::kernel &&
         so_.h_mode == sph::HMode::adaptive;
}

std::vector<double> GravityCoupling::point_eps() const {
  std::vector<double> eps(points_.size(), cfg_.gravity.point_softening);
  for (std::size_t k = 0; k < eps.size(); ++k) eps[k] = std::max(eps[k], racc_[k]);
  return eps;
}

void GravityCoupling::add_forces(sph::GasState& gas) {
  const std::uint8_t* active = active_mask(gas);
  self_gravity(gas, active);
  point_forces(gas, active);
}

void GravityCoupling::self_gravity(sph::GasState& gas, const std::uint8_t* active) {
  if (!cfg_.gravity.enabled) return;
  const std::size_t n = gas.size();
  const bool gh = grad_h();
  if (gh) {
    auto t = timers_.scope("grad-h zeta");
    // Inactive particles keep the zeta of their last evaluation (like their Omega and rho); if
    // some are not stored (first call, restart, accretion) everyone is recomputed.
    const std::uint8_t* mask = active;
    if (mask && !zeta_store_.gather(gas.id, zeta_)) mask = nullptr;
    grad_h_zeta(gas, so_.kernel, zeta_, mask);
    zeta_store_.scatter(gas.id, zeta_);
  }
  const auto gv = gravity::GasView::of(gas.x, gas.y, gas.z, gas.m, gas.h, gh ? &zeta_ : nullptr);
  auto t = timers_.scope("self-gravity");
  gravity::GasOutput out = gravity::GasOutput::of(n, gx_, gy_, gz_);
  out.active = active;
  if (cfg_.gravity.method == GravityMethod::tree)
    gravity::tree_accelerations(gv, cfg_.gravity.tree, out);
  else
    gravity::direct_accelerations(gv, gv, cfg_.gravity.tree, out);
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.wants(i)) continue;
    gas.ax[i] += gx_[i];
    gas.ay[i] += gy_[i];
    gas.az[i] += gz_[i];
  }
}

void GravityCoupling::point_forces(sph::GasState& gas, const std::uint8_t* active) {
  if (!leapfrog_points()) return;
  const std::size_t np = points_.size();
  for (auto& a : points_.acc) a = Vec3::Zero();
  if (np == 0) return;
  auto t = timers_.scope("points");
  const std::vector<double> eps = point_eps();
  const auto gv = gravity::GasView::of(gas.x, gas.y, gas.z, gas.m, gas.h);
  const gravity::GasOutput go{gas.ax.data(), gas.ay.data(), gas.az.data(), nullptr, active};
  gravity::point_mass_gas_forces(gv, gravity::PointView::of(points_.pos, points_.mass, &eps),
                                 cfg_.gravity.tree, go,
                                 gravity::PointOutput{points_.acc.data(), nullptr});
  // Point-point: Plummer softening by the larger of the two softening lengths.
  const double G = cfg_.gravity.tree.G;
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = i + 1; j < np; ++j) {
      const Vec3 d = points_.pos[j] - points_.pos[i];
      const double e = std::max(eps[i], eps[j]), r2 = d.squaredNorm() + e * e;
      const Vec3 f = G * d / (r2 * std::sqrt(r2));
      points_.acc[i] += points_.mass[j] * f;
      points_.acc[j] -= points_.mass[i] * f;
    }
}

void GravityCoupling::kick(double dt) {
  if (!leapfrog_points()) return;
  for (std::size_t k = 0; k < points_.size(); ++k) points_.vel[k] += dt * points_.acc[k];
}

void GravityCoupling::drift(double dt) {
  if (!leapfrog_points()) return;
  for (std::size_t k = 0; k < points_.size(); ++k) points_.pos[k] += dt * points_.vel[k];
}

double GravityCoupling::timestep() const {
  double dt = INFINITY;
  if (!leapfrog_points()) return dt;
  const std::vector<double> eps = point_eps();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const double a = points_.acc[k].norm();
    if (a > 0 && eps[k] > 0) dt = std::min(dt, so_.force_factor * std::sqrt(eps[k] / a));
  }
  return dt;
}

std::vector<double> GravityCoupling::save_zeta(const sph::GasState& gas) const {
  std::vector<double> z;
  if (!grad_h() || !zeta_store_.gather(gas.id, z)) z.clear();
  return z;
}

void GravityCoupling::restore_zeta(const sph::GasState& gas, const std::vector<double>& zeta) {
  if (zeta.size() != gas.size()) return reset();
  zeta_store_.scatter(gas.id, zeta);
}

}  // namespace orbita::sim::coupling
