#include "self_gravity.hpp"

#include <algorithm>

#include "active_mask.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::sim {

SelfGravity::SelfGravity(const GravityOptions& g, const sph::SphOptions& so,
                         const sph::GasState& gas, CollisionlessSet* coll, PhaseTimers& timers,
                         const par::Comm* comm)
    : opt_(g),
      grad_h_(wants_gravity_zeta(g, so)),
      gas_(gas),
      coll_(coll),
      timers_(timers),
      comm_(comm) {
  if (grad_h_ && !so.gravity_zeta)
    throw std::logic_error("self-gravity's grad-h term needs SphOptions::gravity_zeta");
  // The kernel's self potential phi(0, h) = phi0 / h: that of one unit mass with h = 1.
  const std::vector<double> zero{0.0}, one{1.0};
  std::vector<double> ax, ay, az, phi;
  const auto v = gravity::GasView::of(zero, zero, zero, one, one);
  gravity::direct_accelerations(v, v, opt_.tree, gravity::GasOutput::of(1, ax, ay, az, &phi));
  self_phi0_ = phi[0];
}

bool wants_gravity_zeta(const GravityOptions& g, const sph::SphOptions& so) {
  return g.enabled && g.tree.grad_h && g.tree.softening == gravity::Softening::kernel &&
         so.h_mode == sph::HMode::adaptive;
}

gravity::GasView SelfGravity::sources(const sph::GasState& gas, const std::vector<double>* zeta,
                                      const std::uint8_t* active) const {
  offset_ = 0;
  coll_offset_ = gas.size();
  if (distributed() && opt_.across_ranks == RankTree::essential)
    return essential_sources(gas, zeta, active);
  if (distributed()) return gathered_sources(gas, zeta);
  if (!with_collisionless()) return gravity::GasView::of(gas.x, gas.y, gas.z, gas.m, gas.h, zeta);
  const CollisionlessParticles& p = coll_->p;
  auto join = [](std::vector<double>& out, const std::vector<double>& a,
                 const std::vector<double>& b) {
    out.assign(a.begin(), a.end());
    out.insert(out.end(), b.begin(), b.end());
  };
  join(sx_, gas.x, p.x);
  join(sy_, gas.y, p.y);
  join(sz_, gas.z, p.z);
  join(sm_, gas.m, p.m);
  join(sh_, gas.h, p.eps);
  if (zeta) {
    szeta_.assign(zeta->begin(), zeta->end());
    szeta_.resize(gas.size() + p.size(), 0.0);  // no grad-h term for fixed softenings
  }
  return gravity::GasView::of(sx_, sy_, sz_, sm_, sh_, zeta ? &szeta_ : nullptr);
}

void SelfGravity::solve(const gravity::GasView& v, const gravity::GasOutput& out) const {
  if (opt_.method == GravityMethod::tree)
    gravity::tree_accelerations(v, opt_.tree, out);
  else
    gravity::direct_accelerations(v, v, opt_.tree, out);
}

void SelfGravity::accelerate(sph::GasState& gas) {
  const std::uint8_t* active = active_mask(gas);
  const std::size_t n = gas.size();
  const bool gh = grad_h_ && n > 0;
  // The grad-h factors zeta/Omega come from the density pass (SphOptions::gravity_zeta); the
  // inactive particles keep those of their last evaluation, like their Omega and rho.
  auto t = timers_.scope("self-gravity");
  const gravity::GasView gv = sources(gas, gh ? &gas.zeta : nullptr, active);
  gravity::GasOutput out = gravity::GasOutput::of(gv.n, gx_, gy_, gz_);
  if (distributed()) {  // this rank's particles only, and its slice of the collisionless ones
    mask_.assign(gv.n, 0);
    for (std::size_t i = 0; i < n; ++i) mask_[offset_ + i] = active ? active[i] : 1;
    // Its share of the active collisionless particles (the same list on every rank): an equal
    // count, whatever their kinds (a slice by index gave one rank the dark matter and the other
    // the stars, whose short steps make them active far more often).
    coll_active_.clear();
    for (std::size_t i = 0; with_collisionless() && i < coll_->size(); ++i)
      if (coll_->active[i]) coll_active_.push_back(static_cast<std::uint32_t>(i));
    const auto [first, last] = share(coll_active_.size());
    for (std::size_t k = first; k < last; ++k) mask_[coll_offset_ + coll_active_[k]] = 1;
    out.active = mask_.data();
  } else if (with_collisionless()) {
    // One mask over both: the gas's (all when it has none) and the collisionless particles'.
    mask_.assign(n, 1);
    if (active) std::copy(active, active + n, mask_.begin());
    mask_.insert(mask_.end(), coll_->active.begin(), coll_->active.end());
    out.active = mask_.data();
  } else {
    out.active = active;
  }
  solve(gv, out);
  if (distributed() && with_collisionless())
    for (auto* a : {&gx_, &gy_, &gz_}) gather_coll(*a, coll_offset_, &coll_active_);
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.wants(offset_ + i)) continue;
    gas.ax[i] += gx_[offset_ + i];
    gas.ay[i] += gy_[offset_ + i];
    gas.az[i] += gz_[offset_ + i];
  }
}

// The collisionless part of the solve done in accelerate(gas) of the same evaluation.
void SelfGravity::accelerate(CollisionlessSet& c) {
  if (!with_collisionless()) return;
  const std::size_t n = coll_offset_;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.active[i]) continue;
    c.p.ax[i] += gx_[n + i];
    c.p.ay[i] += gy_[n + i];
    c.p.az[i] += gz_[n + i];
  }
}

void SelfGravity::add_potential(const sph::GasState& g, Conserved& c) const {
  const gravity::GasView gv = sources(g, nullptr, nullptr);
  // The accelerations go to the scratch of accelerate() (unused between evaluations).
  std::vector<double> phi;
  gravity::GasOutput out = gravity::GasOutput::of(gv.n, gx_, gy_, gz_, &phi);
  const auto [first, last] = share(with_collisionless() ? coll_->size() : 0);
  if (distributed()) {  // this rank's share of W (GasSystem::conserved sums the ranks')
    std::vector<std::uint8_t> mine(gv.n, 0);
    std::fill(mine.begin() + static_cast<std::ptrdiff_t>(offset_),
              mine.begin() + static_cast<std::ptrdiff_t>(offset_ + g.size()), 1);
    std::fill(mine.begin() + static_cast<std::ptrdiff_t>(coll_offset_ + first),
              mine.begin() + static_cast<std::ptrdiff_t>(coll_offset_ + last), 1);
    out.active = mine.data();
    solve(gv, out);
    gravity::GasView own = gv;
    own.n = g.size();
    own.m += offset_;
    c.potential += gravity::potential_energy(own, phi.data() + offset_);
    gravity::GasView slice = gv;
    slice.n = last - first;
    slice.m += coll_offset_ + first;
    c.potential += gravity::potential_energy(slice, phi.data() + coll_offset_ + first);
  } else {
    solve(gv, out);
    c.potential += gravity::potential_energy(gv, phi.data());
  }
  if (!with_collisionless()) return;
  // A collisionless particle's fixed softening makes its self term a constant, left out of its
  // Potential and of the energy (so that 2K/|W| is the virial ratio of the particles).
  CollisionlessParticles& p = coll_->p;
  for (std::size_t i = first; i < last; ++i) {
    const double self = p.m[i] * self_phi0_ / p.eps[i];
    p.phi[i] += phi[coll_offset_ + i] - self;
    c.potential -= 0.5 * p.m[i] * self;
  }
  if (distributed()) gather_coll(p.phi, 0, nullptr);
}

std::pair<std::size_t, std::size_t> SelfGravity::share(std::size_t n) const {
  if (!distributed()) return {0, n};
  const auto r = static_cast<std::size_t>(comm_->rank()),
             p = static_cast<std::size_t>(comm_->size());
  return {n * r / p, n * (r + 1) / p};
}

// a[at + i] for every i of `list` (every collisionless particle when null) from the rank whose
// share holds it (allgather: the shares are contiguous in the list and in rank order).
void SelfGravity::gather_coll(std::vector<double>& a, std::size_t at,
                              const std::vector<std::uint32_t>* list) const {
  const std::size_t n = list ? list->size() : coll_->size();
  auto index = [&](std::size_t k) { return at + (list ? (*list)[k] : k); };
  const auto [first, last] = share(n);
  std::vector<double> mine;
  mine.reserve(last - first);
  for (std::size_t k = first; k < last; ++k) mine.push_back(a[index(k)]);
  std::vector<double> all;
  std::vector<int> counts;
  comm_->allgather(mine, all, counts);
  for (std::size_t k = 0; k < n; ++k) a[index(k)] = all[k];
}

}  // namespace orbita::sim
