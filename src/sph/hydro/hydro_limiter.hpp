#pragma once
// The Saitoh & Makino (2009) time-step limiter: a particle's step stays within a factor
// 2^bin_difference of its neighbours' (|r_ij| < R max(h_i, h_j)). limit_timesteps is a separate
// neighbour pass over the pairs with an active member; limit_pairs gathers the same caps inside
// the force loop (as Phantom does).
#include <omp.h>

#include <atomic>
#include <cmath>

#include "hydro_impl.hpp"

namespace orbita::sph {

namespace detail {
// Atomic target = min(target, v): several leaves may reach the same neighbour.
inline void atomic_min(double& target, double v) {
  std::atomic_ref<double> a(target);
  double cur = a.load(std::memory_order_relaxed);
  while (v < cur && !a.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}
}  // namespace detail

template <class K, int Dim>
void HydroImpl<K, Dim>::limit_timesteps(const GasState& s, double factor,
                                        std::vector<double>& cap) {
  auto t = timers_.scope("limiter");
  const std::size_t n = s.size();
  cap.assign(n, INFINITY);
  if (leaf_active_.size() != tree_.leaves().size() || tree_.size() != n)
    throw RunError("SPH timestep limiter called without a current density pass");
#pragma omp parallel if (n > kParallelMin)
  {
    Candidates c;
#pragma omp for schedule(dynamic, 8)
    for (std::size_t l = 0; l < tree_.leaves().size(); ++l)
      if (leaf_active_[l]) limiter_leaf(s, l, factor, c, cap);
  }
}

template <class K, int Dim>
void HydroImpl<K, Dim>::limiter_leaf(const GasState& s, std::size_t l, double factor, Candidates& c,
                                     std::vector<double>& cap) const {
  const auto& node = tree_.node(tree_.leaves()[l]);
  tree_.gather(l, R * node.hmax, R, c);
  const std::size_t nc = c.size();
  for (std::uint32_t i = node.start; i < node.start + node.count; ++i) {
    if (!s.active[i]) continue;
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
    const double r2i = R * R * s.h[i] * s.h[i];
    const double capj = factor * s.dt_stable[i];
    double capi = INFINITY;
    for (std::size_t k = 0; k < nc; ++k) {
      const std::uint32_t j = c.j[k];
      const double dx = xi - c.x[k], dy = yi - c.y[k], dz = zi - c.z[k];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (j == i || (r2 >= r2i && r2 >= R * R * s.h[j] * s.h[j])) continue;
      capi = std::min(capi, factor * s.dt_stable[j]);
      detail::atomic_min(cap[j], capj);
    }
    detail::atomic_min(cap[i], capi);
  }
}

// Active i is capped by its neighbours' current dt_stable, and caps its neighbours with min(its
// dt_stable of the step just ended, its new hydro-only Courant/force step): the operators'
// forces, added after the force loop, are seen at the next step end of i, one step late.
template <class K, int Dim>
void HydroImpl<K, Dim>::limit_pairs(const GasState& s, std::uint32_t i,
                                    const std::vector<std::uint32_t>& nb, double capi) {
  const double factor = std::ldexp(1.0, opt_.integrator.bin_difference);
  const double own = std::min(s.dt_stable[i], particle_timestep(opt_, s, i));
  const double capj = factor * own;
  for (const std::uint32_t j : nb)
    detail::atomic_min(caps_[j], capj);  // loads atomically, writes only when lower
  detail::atomic_min(caps_[i], factor * capi);
}

}  // namespace orbita::sph
