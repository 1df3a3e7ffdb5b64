#include "self_gravity.hpp"

#include "active_mask.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/sph/grad_h.hpp"

namespace orbita::sim {

SelfGravity::SelfGravity(const GravityOptions& g, const sph::SphOptions& so,
                         const sph::GasState& gas, PhaseTimers& timers)
    : opt_(g), h_mode_(so.h_mode), gas_(gas), timers_(timers) {}

bool SelfGravity::grad_h() const {
  return opt_.tree.grad_h && opt_.tree.softening == gravity::Softening::kernel &&
         h_mode_ == sph::HMode::adaptive;
}

void SelfGravity::accelerate(sph::GasState& gas) {
  const std::uint8_t* active = active_mask(gas);
  const std::size_t n = gas.size();
  const bool gh = grad_h();
  if (gh) {
    auto t = timers_.scope("grad-h zeta");
    // Inactive particles keep the zeta of their last evaluation (like their Omega and rho); if
    // some are not stored (first call, restart, accretion) everyone is recomputed.
    const std::uint8_t* mask = active;
    if (mask && !zeta_store_.gather(gas.id, zeta_)) mask = nullptr;
    sph::grad_h_zeta(gas, opt_.tree.kernel, zeta_, mask);
    zeta_store_.scatter(gas.id, zeta_);
  }
  const auto gv = gravity::GasView::of(gas.x, gas.y, gas.z, gas.m, gas.h, gh ? &zeta_ : nullptr);
  auto t = timers_.scope("self-gravity");
  gravity::GasOutput out = gravity::GasOutput::of(n, gx_, gy_, gz_);
  out.active = active;
  if (opt_.method == GravityMethod::tree)
    gravity::tree_accelerations(gv, opt_.tree, out);
  else
    gravity::direct_accelerations(gv, gv, opt_.tree, out);
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.wants(i)) continue;
    gas.ax[i] += gx_[i];
    gas.ay[i] += gy_[i];
    gas.az[i] += gz_[i];
  }
}

void SelfGravity::add_potential(const sph::GasState& g, Conserved& c) const {
  const auto gv = gravity::GasView::of(g.x, g.y, g.z, g.m, g.h);
  std::vector<double> ax, ay, az, phi;
  const auto out = gravity::GasOutput::of(g.size(), ax, ay, az, &phi);
  if (opt_.method == GravityMethod::tree)
    gravity::tree_accelerations(gv, opt_.tree, out);
  else
    gravity::direct_accelerations(gv, gv, opt_.tree, out);
  c.potential += gravity::potential_energy(gv, phi.data());
}

void SelfGravity::save(State& st) const {
  std::vector<double> z;
  if (grad_h() && zeta_store_.gather(gas_.id, z)) st["gravity_zeta"] = std::move(z);
}

void SelfGravity::restore(const State& st) {
  const auto it = st.find("gravity_zeta");
  zeta_store_.clear();
  if (it != st.end() && it->second.size() == gas_.size()) zeta_store_.scatter(gas_.id, it->second);
}

}  // namespace orbita::sim
