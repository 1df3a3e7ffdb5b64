#pragma once
// HydroImpl::forces: for the active particles, the hydro accelerations, du/dt, div v, dh/dt and
// the largest pair signal speed, from the pair terms of hydro_pair.hpp; with individual time steps
// also the limiter caps of their neighbours (hydro_limiter.hpp).
#include <omp.h>

#include <cmath>

#include "force_scratch.hpp"
#include "hydro_impl.hpp"

namespace orbita::sph {

template <class K, int Dim>
void HydroImpl<K, Dim>::forces(GasState& s) {
  auto t = timers_.scope("forces");
  const std::size_t n = s.size();
  // The ghosts' h arrive from their ranks after density() (unchanged on one rank).
  if (!s.halo.empty()) tree_.update_hmax(s.h.data());
  pterm_.resize(n);
  // Limiter caps gathered in the force loop (individual time steps only).
  const bool limit = opt_.integrator.individual_timesteps && s.dt_stable.size() == n;
  if (limit)
    caps_.assign(n, INFINITY);
  else
    caps_.clear();
  const bool lecture = opt_.force == ForceForm::lecture;
  for (std::size_t i = 0; i < n; ++i)
    pterm_[i] = lecture ? s.P[i] / s.rho[i] : s.P[i] / (s.omega[i] * s.rho[i] * s.rho[i]);
  std::uint64_t count = 0;
#pragma omp parallel reduction(+ : count) if (n > kParallelMin)
  {
    ForceScratch w;
    std::vector<std::uint32_t> nb;  // neighbours of the current particle (limiter)
#pragma omp for schedule(dynamic, 8)
    for (std::size_t l = 0; l < tree_.leaves().size(); ++l)
      if (leaf_active_[l]) force_leaf(s, l, w, count, nb);
  }
  force_interactions_ = count;
  // Not held through what follows (self-gravity, outputs): the memory peak.
  pterm_.clear();
  pterm_.shrink_to_fit();
}

template <class K, int Dim>
void HydroImpl<K, Dim>::force_leaf(GasState& s, std::size_t l, ForceScratch& w,
                                   std::uint64_t& count, std::vector<std::uint32_t>& nb) {
  const auto& node = tree_.node(tree_.leaves()[l]);
  tree_.gather(l, R * node.hmax, R, w.c);
  const bool lecture = opt_.force == ForceForm::lecture;
  const bool evolve_u = opt_.eos.evolves_u();
  const PairSwitches sw{lecture, opt_.viscosity, opt_.conductivity && evolve_u, opt_.beta,
                        opt_.alpha_u};
  const bool limit = !caps_.empty();
  w.load(s, pterm_, opt_.alpha, sw);
  for (std::uint32_t i = node.start; i < node.start + node.count; ++i) {
    if (!s.active[i]) continue;
    const double alpha_i = viscosity_alpha(opt_, s, i);
    const PairParticle pi{s.x[i],   s.y[i],  s.z[i], s.vx[i], s.vy[i],   s.vz[i], s.h[i],
                          s.rho[i], s.cs[i], s.P[i], s.u[i],  pterm_[i], alpha_i};
    const std::size_t nn = w.pack(pi.x, pi.y, pi.z, R * R * pi.h * pi.h, R * R, i);
    double capi = INFINITY;  // limiter: min over neighbours of dt_stable_j
    if (limit) {
      nb.clear();
      for (std::size_t p = 0; p < nn; ++p) {
        const std::uint32_t j = w.c.j[w.k[p]];
        capi = std::min(capi, s.dt_stable[j]);
        nb.push_back(j);
      }
    }
    const PairSums a = pair_sums<kernels::Kernel<K, Dim>>(pi, w, nn, sw);
    count += nn;
    s.ax[i] = a.ax;
    s.ay[i] = a.ay;
    s.az[i] = a.az;
    // div v_i = -(1/(Omega_i rho_i)) sum_j m_j v_ij . grad W(h_i)  (Price 2012, eq. 40)
    s.divv[i] = -a.du / (s.omega[i] * pi.rho);
    const double pdv = lecture ? pi.P / (pi.rho * pi.rho) * a.du : pi.pterm * a.du;
    s.dudt[i] = evolve_u ? pdv + a.dv : 0.0;
    s.dhdt[i] = pi.h * s.divv[i] / Dim;
    s.vsig[i] = a.vsig;
    if (limit) limit_pairs(s, i, nb, capi);
  }
}

}  // namespace orbita::sph
