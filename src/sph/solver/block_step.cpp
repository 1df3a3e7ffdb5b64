// Individual power-of-two time steps: one block (scheme in integrator.hpp; Price et al. 2018,
// PASA 35, e031, sec. 2.3.4; limiter of Saitoh & Makino 2009, ApJ 697, L99).
#include <algorithm>
#include <cmath>
#include <string>

#include "closing_kick.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sph/integrator.hpp"

namespace orbita::sph {

namespace {

// Smallest bin b in [lowest, top] with T / 2^b <= dt; throws when even the top bin is too long.
int bin_for(double dt, double T, int lowest, int top) {
  int b = lowest;
  while (b < top && std::ldexp(T, -b) > dt) ++b;
  if (std::ldexp(T, -b) > dt * (1.0 + 1e-12))
    throw RunError("SPH particle step " + std::to_string(dt) + " is below the smallest bin of a " +
                   std::to_string(T) + " block; raise [integrator] max_bins");
  return b;
}

}  // namespace

void Integrator::block(GasState& s, double T) {
  const SphOptions& o = hydro_.options();
  const int top = o.max_bins - 1;
  // A block longer than 2^top times the smallest stable step is split into equal blocks.
  double lo = INFINITY;
  for (double d : s.dt_stable) lo = std::min(lo, d);
  if (T > std::ldexp(lo, top)) {
    const double k = std::ceil(T / std::ldexp(lo, top));
    for (double j = 0; j < k; ++j) block(s, T / k);
    return;
  }
  const std::size_t n = s.size();
  const bool evolve_u = o.eos.evolves_u();
  const std::uint64_t N = std::uint64_t{1} << top;  // ticks per block
  const double tick = T / static_cast<double>(N);
  s.active.assign(n, 1);
  s.bin.assign(n, 0);
  s.tick_begin.assign(n, 0);
  s.tick_end.assign(n, 0);
  histogram_.assign(static_cast<std::size_t>(o.max_bins), 0);
  // Starts a step of bin b at tick t: first half kick v += (dt_i/2) a, u += (dt_i/2) du/dt.
  auto start = [&](std::size_t i, int b, std::uint64_t t) {
    const std::uint64_t L = N >> b;
    s.bin[i] = static_cast<std::uint8_t>(b);
    s.tick_begin[i] = t;
    s.tick_end[i] = t + L;
    const double hdt = 0.5 * tick * static_cast<double>(L);
    s.vhx[i] = s.vx[i] + hdt * s.ax[i];
    s.vhy[i] = s.vy[i] + hdt * s.ay[i];
    s.vhz[i] = s.vz[i] + hdt * s.az[i];
    s.uh[i] = evolve_u ? s.u[i] + hdt * s.dudt[i] : s.u[i];
    ++histogram_[b];
  };
  for (std::size_t i = 0; i < n; ++i) start(i, bin_for(s.dt_stable[i], T, 0, top), 0);

  const Box& box = hydro_.box();
  const bool evolve_h = o.h_mode != HMode::global;
  const Eos& eos = o.eos;
  std::uint64_t t = 0;
  while (t < N) {
    std::uint64_t next = N;
    for (std::size_t i = 0; i < n; ++i) next = std::min(next, s.tick_end[i]);
    if (coupling_) {
      // The bodies live on the smallest bin: substeps no longer than their own stable step.
      const double dtc = coupling_->timestep();
      if (std::isfinite(dtc)) {
        const std::uint64_t Lc = N >> bin_for(dtc, T, 0, top);
        next = std::min(next, (t / Lc + 1) * Lc);
      }
    }
    const double dts = tick * static_cast<double>(next - t);
    if (coupling_) coupling_->kick(0.5 * dts);
    t = next;
    std::size_t nactive = 0;
    for (std::size_t i = 0; i < n; ++i) {
      // Drift everyone with the half-step velocity; h by dh/dt = h div v / d and, for the
      // particles not re-evaluated, rho by drho/dt = -rho div v (the same rule, as rho ~ h^-d).
      s.x[i] = box.wrap(0, s.x[i] + dts * s.vhx[i]);
      s.y[i] = box.wrap(1, s.y[i] + dts * s.vhy[i]);
      s.z[i] = box.wrap(2, s.z[i] + dts * s.vhz[i]);
      if (evolve_h) s.h[i] *= std::exp(dts * s.dhdt[i] / s.h[i]);
      const bool act = s.tick_end[i] == t;
      s.active[i] = act ? 1 : 0;
      nactive += act;
      // Prediction to the current time from the step start: v = v_0 + (t - t_0) a_0, written
      // from the half-step value (for active particles this is the end-of-step predictor).
      const double dtau = tick * (static_cast<double>(t - s.tick_begin[i]) -
                                  0.5 * static_cast<double>(s.tick_end[i] - s.tick_begin[i]));
      s.vx[i] = s.vhx[i] + dtau * s.ax[i];
      s.vy[i] = s.vhy[i] + dtau * s.ay[i];
      s.vz[i] = s.vhz[i] + dtau * s.az[i];
      if (evolve_u) s.u[i] = s.uh[i] + dtau * s.dudt[i];
      if (!act) {
        s.rho[i] *= std::exp(-dts * s.divv[i]);
        const auto e = eos.evaluate(s.rho[i], s.u[i], s.x[i], s.y[i]);
        s.P[i] = e.P;
        s.cs[i] = e.c;
        s.u[i] = e.u;
      }
    }
    if (coupling_) coupling_->drift(dts);
    evaluate(s);  // active particles only; permutes s into tree order (all arrays travel)
    ++substeps_;
    particle_updates_ += nactive;
    work_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.active[i]) continue;
      const double dti = tick * static_cast<double>(s.tick_end[i] - s.tick_begin[i]);
      detail::closing_kick(s, i, 0.5 * dti, evolve_u, eos);
      work_[i] = dti;
    }
    if (coupling_) coupling_->kick(0.5 * dts);
    hydro_.update_viscosity(s, work_);
    stable_steps(s, false);  // own step + limiter for the active; cap_ for their neighbours
    if (t == N) break;
    for (std::size_t i = 0; i < n; ++i) {
      if (s.active[i]) {
        // New bin: smaller steps at any step end; a larger step only when t is a multiple of it.
        int b = bin_for(s.dt_stable[i], T, 0, top);
        while (b < s.bin[i] && t % (N >> b) != 0) ++b;
        start(i, b, t);
      } else if (cap_[i] < s.dt_stable[i]) {
        // Woken by a neighbour: end at the next multiple of the shorter step, and correct the
        // half kick so the step is a symmetric KDK over its actual length t_end - t_0.
        s.dt_stable[i] = cap_[i];
        const int b = bin_for(cap_[i], T, s.bin[i], top);
        const std::uint64_t L = N >> b;
        const std::uint64_t end = (t / L + 1) * L;
        if (end < s.tick_end[i]) {
          const double back = 0.5 * tick * static_cast<double>(s.tick_end[i] - end);
          s.vhx[i] -= back * s.ax[i];
          s.vhy[i] -= back * s.ay[i];
          s.vhz[i] -= back * s.az[i];
          if (evolve_u) s.uh[i] -= back * s.dudt[i];
          s.tick_end[i] = end;
          s.bin[i] = static_cast<std::uint8_t>(b);
        }
      }
    }
  }
  // Everyone ended at tick N and was evaluated there: synchronised and active.
}

}  // namespace orbita::sph
