#pragma once
// HydroImpl::density: the tree permutation, then per active particle h (by the mode), rho and
// Omega_i = 1 + (h_i/(d rho_i)) d rho_i/dh, and P, c_s (and u for a barotropic EOS) from the EOS.
//   global   the lecture's h = h0 / <rho>^(1/d), one h for all, updated after each pass
//   evolved  h by dh/dt = -h/(d rho) d rho/dt (drifted by the driver), rho by summation
//   adaptive h_i solving rho_i(h_i) = m_i (eta/h_i)^d by Newton-Raphson on
//            f(h) = m (eta/h)^d - rho(h), safeguarded by bisection (Price 2012, sec. 2.6)
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "density_sum.hpp"
#include "hydro_impl.hpp"

namespace orbita::sph {

template <class K, int Dim>
void HydroImpl<K, Dim>::density(GasState& s) {
  const std::size_t n = s.size();
  sort_into_tree_order(s);
  auto t = timers_.scope("density");
  if (opt_.gravity_zeta && s.zeta.size() != n) s.zeta.assign(n, 0.0);  // the first pass
  const bool global = opt_.h_mode == HMode::global;
  double mmean = 0;
  if (global) {
    for (std::size_t i = 0; i < n; ++i) mmean += s.m[i];
    mmean = n > 0 ? mmean / static_cast<double>(n) : 0.0;
    if (h_global_ <= 0) h_global_ = s.h.empty() ? 0.0 : s.h[0];
    std::fill(s.h.begin(), s.h.end(), h_global_);
    if (opt_.h0 > 0 && self_eps_ > 0 && n > 0) set_epsilon_from_h0(mmean);
  }
  tree_.update_hmax(s.h.data());
  std::uint64_t count = 0;
  bool failed = false;
#pragma omp parallel reduction(+ : count) reduction(|| : failed) if (n > kParallelMin)
  {
    DensityScratch w;
#pragma omp for schedule(dynamic, 8)
    for (std::size_t l = 0; l < tree_.leaves().size(); ++l) {
      if (!leaf_active_[l]) continue;
      if (opt_.h_mode == HMode::adaptive) {
        if (!adaptive_leaf(s, l, w, count)) failed = true;
      } else {
        fixed_h_leaf(s, l, w, count);
      }
    }
  }
  if (failed) throw RunError("SPH smoothing-length iteration did not converge");
  density_interactions_ = count;
  tree_.update_hmax(s.h.data());
  if (global) update_global_h(s, mmean);
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.active[i]) continue;
    const auto e = opt_.eos.evaluate(s.rho[i], s.u[i], s.x[i], s.y[i]);
    s.P[i] = e.P;
    s.cs[i] = e.c;
    s.u[i] = e.u;
  }
}

// When every particle is active (global steps, and the end of every block of individual steps)
// the tree is rebuilt over all particles and every array of `s` permuted into its order (ids and
// the integer arrays travel along), so that neighbours are close in memory. A substep with
// inactive particles keeps the order of that rebuild and only refits the boxes
// (NeighbourTree::adopt): O(N) with no selection and no permutation of the ~30 arrays. The
// rule depends on the state alone, and checkpoints are taken at block ends (all active), so a
// restarted run meets the same trees. With a halo (several ranks) the tree is always rebuilt.
template <class K, int Dim>
void HydroImpl<K, Dim>::sort_into_tree_order(GasState& s) {
  auto t = timers_.scope("tree");
  const std::size_t n = s.size();
  if (s.active.size() != n) s.active.assign(n, 1);
  // Ghosts (copies from other ranks, sph/gas_state.hpp) are never active and do not count.
  bool all_active = true;
  for (std::size_t i = 0; i < n && all_active; ++i) all_active = s.active[i] || s.is_ghost(i);
  if (all_active || !s.halo.empty()) {  // a halo's particles are new at every evaluation
    tree_.build(s.x.data(), s.y.data(), s.z.data(), n, box_, NeighbourTree::kDefaultLeafSize,
                own_prefix(s));
    s.permute(tree_.order());
    tree_.set_identity_order(s.x.data(), s.y.data(), s.z.data());
  } else {
    tree_.adopt(s.x.data(), s.y.data(), s.z.data(), n, box_);
  }
  mark_active_leaves(s);
}

// The number of particles before the first ghost when the ghosts are all after them (as
// Halo::attach appends them and the tree's two subtrees keep them), else 0.
template <class K, int Dim>
std::size_t HydroImpl<K, Dim>::own_prefix(const GasState& s) {
  if (s.halo.empty()) return 0;
  std::size_t k = 0;
  while (k < s.size() && !s.is_ghost(k)) ++k;
  for (std::size_t i = k; i < s.size(); ++i)
    if (!s.is_ghost(i)) return 0;
  return k;
}

// leaf_active_[l] = 1 when leaf l holds an active particle (s already in tree order).
template <class K, int Dim>
void HydroImpl<K, Dim>::mark_active_leaves(const GasState& s) {
  const auto& leaves = tree_.leaves();
  leaf_active_.assign(leaves.size(), 0);
  for (std::size_t l = 0; l < leaves.size(); ++l) {
    const auto& node = tree_.node(leaves[l]);
    for (std::uint32_t i = node.start; i < node.start + node.count; ++i)
      if (s.active[i]) {
        leaf_active_[l] = 1;
        break;
      }
  }
}

// Global h = h0 / <rho>^(1/d) = eta_eff (<m>/<rho>)^(1/d): the correction's N_H follows h0.
template <class K, int Dim>
void HydroImpl<K, Dim>::set_epsilon_from_h0(double mmean) {
  const double eta_eff = opt_.h0 / std::pow(mmean, 1.0 / Dim);
  try {
    self_eps_ =
        kernels::self_correction_epsilon(opt_.self_correction, opt_.kernel, Dim, R, eta_eff);
  } catch (const InputError&) {  // the same eps >= 1 failure, but the key to change is h0
    throw InputError("[sph] h0 = " + std::to_string(opt_.h0) +
                     " gives h = " + std::to_string(eta_eff) +
                     " (m/rho)^(1/3): too few neighbours for the Dehnen & Aly correction "
                     "(eps >= 1); raise h0 or set self_correction = \"none\"");
  }
}

// The lecture's h = h0 / <rho>^(1/d), used from the next density evaluation on.
template <class K, int Dim>
void HydroImpl<K, Dim>::update_global_h(const GasState& s, double mmean) {
  const std::size_t n = s.size();
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) mean += s.rho[i];
  mean /= static_cast<double>(n);
  const double h0 = opt_.h0 > 0 ? opt_.h0 : opt_.eta * std::pow(mmean, 1.0 / Dim);
  h_global_ = h0 / std::pow(mean, 1.0 / Dim);
}

template <class K, int Dim>
void HydroImpl<K, Dim>::fixed_h_leaf(GasState& s, std::size_t l, DensityScratch& w,
                                     std::uint64_t& count) {
  const auto& node = tree_.node(tree_.leaves()[l]);
  tree_.gather(l, R * node.hmax, 0.0, w.c);
  w.load_masses(s);
  for (std::uint32_t i = node.start; i < node.start + node.count; ++i) {
    if (!s.active[i]) continue;
    const DensitySum sm =
        density_sum<K, Dim>(s.x[i], s.y[i], s.z[i], s.h[i], w, self_eps_ * s.m[i]);
    s.rho[i] = sm.rho;
    s.omega[i] = 1.0;
    count += static_cast<std::uint64_t>(sm.n);
  }
}

// The leaf's particles solved on candidates cached with 10 % headroom in h; regathered with a
// larger radius when some h outgrows the cache.
template <class K, int Dim>
bool HydroImpl<K, Dim>::adaptive_leaf(GasState& s, std::size_t l, DensityScratch& w,
                                      std::uint64_t& count) {
  const auto& node = tree_.node(tree_.leaves()[l]);
  double cache_h = 1.1 * node.hmax;
  for (int attempt = 0; attempt < 8; ++attempt) {
    tree_.gather(l, R * cache_h, 0.0, w.c);
    w.load_masses(s);
    bool outgrown = false;
    for (std::uint32_t i = node.start; i < node.start + node.count && !outgrown; ++i) {
      if (!s.active[i]) continue;
      const HSolve r = solve_h(s, i, w, cache_h, count);
      if (r == HSolve::failed) return false;
      if (r == HSolve::outgrown) outgrown = true, cache_h = 1.5 * s.h[i];
    }
    if (!outgrown) return true;
  }
  return false;
}

// Newton-Raphson for h_i, safeguarded by bisection: f(h) = m (eta/h)^d - rho(h) is positive below
// the root and negative above it, so each evaluation narrows [lo, hi]. On convergence sets h,
// rho and Omega; when h leaves the cached candidates' reach, stores the h reached (outgrown).
template <class K, int Dim>
typename HydroImpl<K, Dim>::HSolve HydroImpl<K, Dim>::solve_h(GasState& s, std::uint32_t i,
                                                              DensityScratch& w, double cache_h,
                                                              std::uint64_t& count) const {
  double h = s.h[i];
  double lo = 0.0, hi = INFINITY;
  for (int it = 0; it < 100; ++it) {
    const DensitySum sm = density_sum<K, Dim>(s.x[i], s.y[i], s.z[i], h, w, self_eps_ * s.m[i]);
    count += static_cast<std::uint64_t>(sm.n);
    const double rho_h = s.m[i] * std::pow(opt_.eta / h, Dim);
    const double f = rho_h - sm.rho;
    const double df = -Dim * rho_h / h - sm.drhodh;
    if (f > 0)
      lo = std::max(lo, h);
    else
      hi = std::min(hi, h);
    double hnew = h - f / df;
    if (!(df < 0) || !std::isfinite(hnew)) hnew = f > 0 ? 1.2 * h : 0.8 * h;
    hnew = std::clamp(hnew, 0.7 * h, 1.4 * h);
    if (hnew <= lo || hnew >= hi) hnew = std::isfinite(hi) ? 0.5 * (lo + hi) : 1.2 * lo;
    if (std::abs(hnew - h) < opt_.h_tolerance * h) {
      s.h[i] = h;
      s.rho[i] = sm.rho;
      s.omega[i] = 1.0 + h / (Dim * sm.rho) * sm.drhodh;
      if (opt_.gravity_zeta) s.zeta[i] = gravity_zeta<K>(s, i, w, static_cast<std::size_t>(sm.n));
      return HSolve::converged;
    }
    h = hnew;
    if (h > cache_h) break;
  }
  if (!(h > cache_h)) return HSolve::failed;
  s.h[i] = h;
  return HSolve::outgrown;
}

}  // namespace orbita::sph
