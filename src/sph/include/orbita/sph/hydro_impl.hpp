#pragma once
// Implementation of Hydro for kernel K in Dim dimensions (instantiated in hydro_<kernel>.cpp).
//
// Density (Price 2012, eqs. 10, 30):  rho_i = sum_j m_j W(r_ij, h_i) - eps m_i W(0, h_i),
//   Omega_i = 1 + (h_i/(d rho_i)) d rho_i/dh,
//   d rho_i/dh = sum_j m_j dW(r_ij, h_i)/dh + d eps m_i W(0, h_i)/h_i,
// eps the Dehnen & Aly (2012, sec. 5.1) self-contribution correction (kernels/self_correction.hpp;
// 0 unless on): a constant of the run, so it has no position gradient (forces unchanged but for
// rho and Omega, momentum still exact) and Omega stays the derivative of the rho actually used.
// Adaptive h solves rho_i = m_i (eta/h_i)^d by Newton-Raphson on f(h) = m (eta/h)^d - rho(h).
// Symmetric momentum and energy equations (Price 2012, eqs. 35 and 37):
//   dv_i/dt = -sum_j m_j [P_i/(Omega_i rho_i^2) grad_i W(h_i) + P_j/(Omega_j rho_j^2) grad_i
//   W(h_j)] du_i/dt = P_i/(Omega_i rho_i^2) sum_j m_j v_ij . grad_i W(h_i)
// plus artificial viscosity and conductivity (hydro_pair.hpp) using the mean kernel gradient.
// Lecture form: dv_i/dt = -(1/rho_i) sum_j m_j (P_j/rho_j) grad_i W(h_i).
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/sph/hydro.hpp"
#include "orbita/sph/hydro_pair.hpp"
#include "orbita/sph/timestep.hpp"
#include "orbita/sph/tree.hpp"

namespace orbita::sph {

template <class K, int Dim>
class HydroImpl final : public Hydro {
  using Kern = kernels::Kernel<K, Dim>;
  static constexpr double R = K::radius;
  // Below this many particles the OpenMP fork/join costs more than the loops.
  static constexpr std::size_t kParallelMin = 4000;

 public:
  HydroImpl(const SphOptions& o, const Box& b)
      : opt_(o),
        box_(b),
        self_eps_(kernels::self_correction_epsilon(o.self_correction, o.kernel, Dim, R, o.eta)) {}

  void density(GasState& s) override {
    const std::size_t n = s.size();
    {
      auto t = timers_.scope("tree");
      tree_.build(s.x.data(), s.y.data(), s.z.data(), n, box_);
      s.permute(tree_.order());
      tree_.set_identity_order();
      if (s.active.size() != n) s.active.assign(n, 1);
      mark_active_leaves(s);
    }
    auto t = timers_.scope("density");
    const bool global = opt_.h_mode == HMode::global;
    const double mmean = global ? mean_mass(s) : 0.0;
    if (global) {
      if (h_global_ <= 0) h_global_ = s.h.empty() ? 0.0 : s.h[0];
      std::fill(s.h.begin(), s.h.end(), h_global_);
      if (opt_.h0 > 0 && self_eps_ > 0 && n > 0) set_epsilon_from_h0(mmean);
    }
    tree_.update_hmax(s.h.data());
    std::uint64_t count = 0;
    bool failed = false;
#pragma omp parallel reduction(+ : count) reduction(|| : failed) if (n > kParallelMin)
    {
      Candidates c;
#pragma omp for schedule(dynamic, 8)
      for (std::size_t l = 0; l < tree_.leaves().size(); ++l) {
        if (!leaf_active_[l]) continue;
        if (opt_.h_mode == HMode::adaptive) {
          if (!adaptive_leaf(s, l, c, count)) failed = true;
        } else {
          fixed_h_leaf(s, l, c, count);
        }
      }
    }
    if (failed) throw RunError("SPH smoothing-length iteration did not converge");
    density_interactions_ = count;
    tree_.update_hmax(s.h.data());
    if (global) {
      // Lecture: h = h0 / <rho>^(1/d), used from the next density evaluation on.
      double mean = 0;
      for (std::size_t i = 0; i < n; ++i) mean += s.rho[i];
      mean /= static_cast<double>(n);
      const double h0 = opt_.h0 > 0 ? opt_.h0 : opt_.eta * std::pow(mmean, 1.0 / Dim);
      h_global_ = h0 / std::pow(mean, 1.0 / Dim);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.active[i]) continue;
      const auto e = opt_.eos.evaluate(s.rho[i], s.u[i], s.x[i], s.y[i]);
      s.P[i] = e.P;
      s.cs[i] = e.c;
      s.u[i] = e.u;
    }
  }

  void forces(GasState& s) override {
    auto t = timers_.scope("forces");
    const std::size_t n = s.size();
    pterm_.resize(n);
    // Limiter caps gathered in the force loop (individual time steps only).
    const bool limit = opt_.individual_timesteps && s.dt_stable.size() == n;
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
      Candidates c;
      std::vector<std::uint32_t> nb;  // neighbours of the current particle (limiter)
#pragma omp for schedule(dynamic, 8)
      for (std::size_t l = 0; l < tree_.leaves().size(); ++l)
        if (leaf_active_[l]) force_leaf(s, l, c, count, nb);
    }
    force_interactions_ = count;
  }

  void limit_timesteps(const GasState& s, double factor, std::vector<double>& cap) override {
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

  const std::vector<double>& limiter_caps() const override {
    return caps_;
  }

  void update_viscosity(GasState& s, double dt) override {
    update_viscosity_switch(opt_, s, dt);
  }
  void update_viscosity(GasState& s, const std::vector<double>& dt) override {
    update_viscosity_switch(opt_, s, dt);
  }

  double timestep(const GasState& s) const override {
    return stable_timestep(opt_, s);
  }
  void particle_timesteps(const GasState& s, std::vector<double>& dt) const override {
    particle_stable_timesteps(opt_, s, dt);
  }

  std::uint64_t force_interactions() const override {
    return force_interactions_;
  }
  std::uint64_t density_interactions() const override {
    return density_interactions_;
  }
  PhaseTimers& timers() override {
    return timers_;
  }
  const PhaseTimers& timers() const override {
    return timers_;
  }
  const SphOptions& options() const override {
    return opt_;
  }
  const Box& box() const override {
    return box_;
  }
  double global_h() const override {
    return h_global_;
  }
  void set_global_h(double h) override {
    h_global_ = h;
  }

 private:
  static double mean_mass(const GasState& s) {
    double m = 0;
    for (std::size_t i = 0; i < s.size(); ++i) m += s.m[i];
    return s.size() > 0 ? m / static_cast<double>(s.size()) : 0.0;
  }

  // Global h = h0 / <rho>^(1/d) = eta_eff (<m>/<rho>)^(1/d): the correction's N_H follows h0.
  void set_epsilon_from_h0(double mmean) {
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

  struct Sum {
    double rho = 0, drhodh = 0;
    int n = 0;
  };

  // The sums at h over the candidates (the particle itself among them, at r = 0), with the self
  // term reduced by self_m = eps m_i (Dehnen & Aly 2012): rho -= self_m W(0, h) and, as
  // dW(0, h)/dh = -d W(0, h)/h, d rho/dh += d self_m W(0, h)/h. self_m = 0 leaves both sums
  // bit for bit unchanged.
  static Sum kernel_sum(const GasState& s, double xi, double yi, double zi, double h,
                        const Candidates& c, double self_m) {
    const double hi = 1.0 / h;
    const double r2max = R * R * h * h;
    double rho = 0, dr = 0;
    int nn = 0;
    const std::size_t nc = c.size();
    for (std::size_t k = 0; k < nc; ++k) {
      const double dx = xi - c.x[k], dy = yi - c.y[k], dz = zi - c.z[k];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= r2max) continue;
      const double q = std::sqrt(r2) * hi;
      const double mj = s.m[c.j[k]];
      double f, df;
      K::f_df(q, f, df);
      rho += mj * f;
      dr += mj * (Dim * f + q * df);
      ++nn;
    }
    if (self_m != 0) {
      const double f0 = K::f(0.0);
      rho -= self_m * f0;
      dr -= Dim * self_m * f0;  // q f'(q) = 0 at q = 0
    }
    const double norm = Kern::sigma * kernels::inverse_power<Dim>(hi);
    return {rho * norm, -dr * norm * hi, nn};
  }

  // leaf_active_[l] = 1 when leaf l holds an active particle (s already in tree order).
  void mark_active_leaves(const GasState& s) {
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

  // Atomic cap[k] = min(cap[k], v): several leaves may reach the same neighbour.
  static void atomic_min(double& target, double v) {
    std::atomic_ref<double> a(target);
    double cur = a.load(std::memory_order_relaxed);
    while (v < cur && !a.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
    }
  }

  void limiter_leaf(const GasState& s, std::size_t l, double factor, Candidates& c,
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
        atomic_min(cap[j], capj);
      }
      atomic_min(cap[i], capi);
    }
  }

  // Limiter inside the force loop (as Phantom does): active i is capped by its neighbours'
  // current dt_stable, and caps its neighbours with min(its dt_stable of the step just ended,
  // its new hydro-only Courant/force step) - the gravity and coupling terms, added later, are
  // only seen at the next step end of i, one step late.
  void limit_pairs(const GasState& s, std::uint32_t i, const std::vector<std::uint32_t>& nb,
                   double capi) {
    const double factor = std::ldexp(1.0, opt_.bin_difference);
    const double vs = courant_signal_speed(s, i);
    const double a = std::sqrt(s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i] + s.az[i] * s.az[i]);
    double own = s.dt_stable[i];
    if (vs > 0) own = std::min(own, opt_.courant * s.h[i] / vs);
    if (a > 0) own = std::min(own, opt_.force_factor * std::sqrt(s.h[i] / a));
    const double capj = factor * own;
    for (const std::uint32_t j : nb)
      atomic_min(caps_[j], capj);  // loads atomically, writes only when lower
    atomic_min(caps_[i], factor * capi);
  }

  void fixed_h_leaf(GasState& s, std::size_t l, Candidates& c, std::uint64_t& count) {
    const auto& node = tree_.node(tree_.leaves()[l]);
    tree_.gather(l, R * node.hmax, 0.0, c);
    for (std::uint32_t i = node.start; i < node.start + node.count; ++i) {
      if (!s.active[i]) continue;
      const Sum sm = kernel_sum(s, s.x[i], s.y[i], s.z[i], s.h[i], c, self_eps_ * s.m[i]);
      s.rho[i] = sm.rho;
      s.omega[i] = 1.0;
      count += static_cast<std::uint64_t>(sm.n);
    }
  }

  // Newton-Raphson for h_i with rho(h) = m (eta/h)^d, on candidates cached with 10 % headroom;
  // regathers with a larger radius when h outgrows the cache.
  bool adaptive_leaf(GasState& s, std::size_t l, Candidates& c, std::uint64_t& count) {
    const auto& node = tree_.node(tree_.leaves()[l]);
    double cache_h = 1.1 * node.hmax;
    for (int attempt = 0; attempt < 8; ++attempt) {
      tree_.gather(l, R * cache_h, 0.0, c);
      bool outgrown = false;
      for (std::uint32_t i = node.start; i < node.start + node.count && !outgrown; ++i) {
        if (!s.active[i]) continue;
        double h = s.h[i];
        bool done = false;
        // Newton-Raphson safeguarded by bisection: f(h) = m (eta/h)^d - rho(h) is positive
        // below the root and negative above it, so each evaluation narrows [lo, hi].
        double lo = 0.0, hi = INFINITY;
        for (int it = 0; it < 100; ++it) {
          const Sum sm = kernel_sum(s, s.x[i], s.y[i], s.z[i], h, c, self_eps_ * s.m[i]);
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
            done = true;
            break;
          }
          h = hnew;
          if (h > cache_h) break;
        }
        if (!done) {
          if (h > cache_h) {
            outgrown = true;
            cache_h = 1.5 * h;
            s.h[i] = h;
          } else {
            return false;
          }
        }
      }
      if (!outgrown) return true;
    }
    return false;
  }

  void force_leaf(GasState& s, std::size_t l, Candidates& c, std::uint64_t& count,
                  std::vector<std::uint32_t>& nb) {
    const auto& node = tree_.node(tree_.leaves()[l]);
    tree_.gather(l, R * node.hmax, R, c);
    const bool lecture = opt_.force == ForceForm::lecture;
    const bool visc = opt_.viscosity;
    const bool evolve_u = opt_.eos.evolves_u();
    const bool cond = opt_.conductivity && evolve_u;
    const double beta = opt_.beta;
    const bool limit = !caps_.empty();
    const std::size_t nc = c.size();
    for (std::uint32_t i = node.start; i < node.start + node.count; ++i) {
      if (!s.active[i]) continue;
      const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
      const double vxi = s.vx[i], vyi = s.vy[i], vzi = s.vz[i];
      const double hi = s.h[i], rhoi = s.rho[i], ci = s.cs[i], Pi = s.P[i], ui = s.u[i];
      const double pti = pterm_[i], alphai = s.alpha[i];
      double capi = INFINITY;  // limiter: min over neighbours of dt_stable_j
      nb.clear();
      const double r2i = R * R * hi * hi;
      double ax = 0, ay = 0, az = 0, du = 0, dv = 0, vsig = 0;
      std::uint64_t nn = 0;
      for (std::size_t k = 0; k < nc; ++k) {
        const std::uint32_t j = c.j[k];
        const double dx = xi - c.x[k], dy = yi - c.y[k], dz = zi - c.z[k];
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double hj = s.h[j];
        if (j == i || (r2 >= r2i && r2 >= R * R * hj * hj)) continue;
        ++nn;
        if (limit) {
          capi = std::min(capi, s.dt_stable[j]);
          nb.push_back(j);
        }
        const double r = std::sqrt(r2);
        const double Fi = Kern::grad_factor(r, hi);
        const double Fj = Kern::grad_factor(r, hj);
        const double mj = s.m[j];
        const double vdx = (vxi - s.vx[j]) * dx + (vyi - s.vy[j]) * dy + (vzi - s.vz[j]) * dz;
        double fpair = lecture ? pterm_[j] / rhoi * Fi : pti * Fi + pterm_[j] * Fj;
        du += mj * vdx * Fi;
        const double Fbar = 0.5 * (Fi + Fj);
        const double w = vdx / r;
        vsig = std::max(vsig, signal_speed(w, ci, s.cs[j], beta));
        if (visc) {
          const double rhobar = 0.5 * (rhoi + s.rho[j]);
          const double Pij = viscous_pi(w, ci, s.cs[j], 0.5 * (alphai + s.alpha[j]), beta, rhobar);
          fpair += Pij * Fbar;
          dv += 0.5 * mj * Pij * vdx * Fbar;
          if (cond)
            dv += mj * conductivity_rate(Pi, s.P[j], ui, s.u[j], opt_.alpha_u, rhobar, Fbar * r);
        } else if (cond) {
          const double rhobar = 0.5 * (rhoi + s.rho[j]);
          dv += mj * conductivity_rate(Pi, s.P[j], ui, s.u[j], opt_.alpha_u, rhobar, Fbar * r);
        }
        ax -= mj * fpair * dx;
        ay -= mj * fpair * dy;
        az -= mj * fpair * dz;
      }
      count += nn;
      s.ax[i] = ax;
      s.ay[i] = ay;
      s.az[i] = az;
      // div v_i = -(1/(Omega_i rho_i)) sum_j m_j v_ij . grad W(h_i)  (Price 2012, eq. 40)
      s.divv[i] = -du / (s.omega[i] * rhoi);
      const double pdv = lecture ? Pi / (rhoi * rhoi) * du : pti * du;
      s.dudt[i] = evolve_u ? pdv + dv : 0.0;
      s.dhdt[i] = hi * s.divv[i] / Dim;
      s.vsig[i] = vsig;
      if (limit) limit_pairs(s, i, nb, capi);
    }
  }

  SphOptions opt_;
  Box box_;
  NeighbourTree tree_;
  PhaseTimers timers_;
  std::vector<double> pterm_;
  std::vector<std::uint8_t> leaf_active_;
  std::vector<double> caps_;
  double h_global_ = 0;
  double self_eps_ = 0;  // Dehnen & Aly eps (0: no correction)
  std::uint64_t force_interactions_ = 0, density_interactions_ = 0;
};

template <class K>
std::unique_ptr<Hydro> make_hydro_for(const SphOptions& o, const Box& b) {
  switch (o.dim) {
    case 1:
      return std::make_unique<HydroImpl<K, 1>>(o, b);
    case 2:
      return std::make_unique<HydroImpl<K, 2>>(o, b);
    case 3:
      return std::make_unique<HydroImpl<K, 3>>(o, b);
    default:
      break;
  }
  throw InputError("SPH dimension must be 1, 2 or 3, not " + std::to_string(o.dim));
}

}  // namespace orbita::sph
