// Individual power-of-two time steps: one block (scheme in gas_system.hpp; Price et al. 2018,
// PASA 35, e031, sec. 2.3.4; limiter of Saitoh & Makino 2009, ApJ 697, L99).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "distributed/distribution.hpp"
#include "kdk.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {

namespace {

// Smallest bin b in [lowest, top] with T / 2^b <= dt; throws when even the top bin is too long.
int bin_for(double dt, double T, int lowest, int top) {
  int b = lowest;
  while (b < top && std::ldexp(T, -b) > dt) ++b;
  if (std::ldexp(T, -b) > dt * (1.0 + 1e-12))
    throw RunError(fmt::format(
        "SPH particle step {} is below the smallest bin of a {} block; raise [integrator] max_bins",
        dt, T));
  return b;
}

}  // namespace

void GasSystem::start_particle_step(std::size_t i, int b, std::uint64_t t, std::uint64_t N,
                                    double tick) {
  const std::uint64_t L = N >> b;
  gas_.bin[i] = static_cast<std::uint8_t>(b);
  gas_.tick_begin[i] = t;
  gas_.tick_end[i] = t + L;
  kdk::half_kick(gas_, i, 0.5 * tick * static_cast<double>(L), hydro_->options().eos.evolves_u());
  ++histogram_[b];
}

void GasSystem::start_collisionless_step(std::size_t i, int b, std::uint64_t t, std::uint64_t N,
                                         double tick) {
  CollisionlessSet& c = *coll_;
  const std::uint64_t L = N >> b;
  c.bin[i] = static_cast<std::uint8_t>(b);
  c.tick_begin[i] = t;
  c.tick_end[i] = t + L;
  c.kick(i, 0.5 * tick * static_cast<double>(L));
  ++histogram_[b];
}

void GasSystem::collisionless_closing_kicks(double tick) {
  CollisionlessSet& c = *coll_;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.active[i]) c.kick(i, 0.5 * tick * static_cast<double>(c.tick_end[i] - c.tick_begin[i]));
}

void GasSystem::block(double T) {
  const sph::SphOptions& o = hydro_->options();
  const int top = o.integrator.max_bins - 1;
  CollisionlessSet& c = *coll_;
  // A block longer than 2^top times the smallest stable step is split into equal blocks.
  double lo = c.min_step();
  for (double d : gas_.dt_stable) lo = std::min(lo, d);
  if (dist_) lo = dist_->comm().min(lo);
  if (T > std::ldexp(lo, top)) {
    const double k = std::ceil(T / std::ldexp(lo, top));
    for (double j = 0; j < k; ++j) block(T / k);
    return;
  }
  const std::size_t n = gas_.size();
  const std::uint64_t N = std::uint64_t{1} << top;  // ticks per block
  const double tick = T / static_cast<double>(N);
  gas_.active.assign(n, 1);
  gas_.bin.assign(n, 0);
  gas_.tick_begin.assign(n, 0);
  gas_.tick_end.assign(n, 0);
  histogram_.assign(static_cast<std::size_t>(o.integrator.max_bins), 0);
  for (std::size_t i = 0; i < n; ++i)
    start_particle_step(i, bin_for(gas_.dt_stable[i], T, 0, top), 0, N, tick);
  c.active.assign(c.size(), 1);
  for (std::size_t i = 0; i < c.size(); ++i)
    start_collisionless_step(i, bin_for(c.dt_stable[i], T, 0, top), 0, N, tick);
  std::uint64_t t = 0;
  while (t < N) {
    std::uint64_t next = N;
    // gas_.size(), not n: on several ranks particles arrive and leave at every evaluation.
    for (std::size_t i = 0; i < gas_.size(); ++i) next = std::min(next, gas_.tick_end[i]);
    for (std::size_t i = 0; i < c.size(); ++i) next = std::min(next, c.tick_end[i]);
    // The bodies live on the smallest bin: substeps no longer than their own stable step.
    if (dist_) next = static_cast<std::uint64_t>(dist_->comm().min(static_cast<double>(next)));
    const double dtb = operator_timestep();
    if (std::isfinite(dtb)) {
      const std::uint64_t Lb = N >> bin_for(dtb, T, 0, top);
      next = std::min(next, (t / Lb + 1) * Lb);
    }
    block_substep(t, next, tick);
    t = next;
    if (t == N) break;
    block_rebin(t, N, tick, top);
  }
  // Everyone ended at tick N and was evaluated there: synchronised and active.
}

// One substep from tick t to tick `next`: everyone drifts, the particles whose step ends at
// `next` are evaluated and get their closing kick.
void GasSystem::block_substep(std::uint64_t t, std::uint64_t next, double tick) {
  const sph::SphOptions& o = hydro_->options();
  const bool evolve_u = o.eos.evolves_u(), evolve_h = o.h_mode != sph::HMode::global;
  std::size_t n = gas_.size();
  const double dts = tick * static_cast<double>(next - t);
  kick_operators(0.5 * dts);
  std::size_t nactive = 0;
  CollisionlessSet& c = *coll_;
  {
    auto tm = hydro_->timers().scope("drift");
    for (std::size_t i = 0; i < n; ++i) kdk::drift(gas_, i, dts, hydro_->box(), evolve_h);
    c.drift_all(dts);
    const bool count = counts_replicated();
    for (std::size_t i = 0; i < c.size(); ++i) {
      c.active[i] = c.tick_end[i] == next ? 1 : 0;
      nactive += count ? c.active[i] : 0;
    }
  }
  {
    auto tm = hydro_->timers().scope("predict");
    for (std::size_t i = 0; i < n; ++i) {
      const bool act = gas_.tick_end[i] == next;
      gas_.active[i] = act ? 1 : 0;
      nactive += act;
      // From the half-step value to the current time: for an active particle the end-of-step
      // predictor, for the others v = v_0 + (t - t_0) a_0.
      const double dtau = tick * (static_cast<double>(next - gas_.tick_begin[i]) -
                                  0.5 * static_cast<double>(gas_.tick_end[i] - gas_.tick_begin[i]));
      kdk::predict(gas_, i, dtau, evolve_u);
      if (!act) kdk::predict_density(gas_, i, dts, o.eos);
    }
  }
  drift_operators(dts);
  evaluate();       // active particles only
  n = gas_.size();  // on several ranks particles arrive and leave in evaluate()
  ++substeps_;
  particle_updates_ += nactive;
  work_.resize(n);
  {
    auto tm = hydro_->timers().scope("kick");
    for (std::size_t i = 0; i < n; ++i) {
      if (!gas_.active[i]) continue;
      const double dti = tick * static_cast<double>(gas_.tick_end[i] - gas_.tick_begin[i]);
      kdk::closing_kick(gas_, i, 0.5 * dti, evolve_u, o.eos);
      work_[i] = dti;
    }
    collisionless_closing_kicks(tick);
  }
  kick_operators(0.5 * dts);
  hydro_->update_viscosity(gas_, work_);
  stable_steps(false);  // own step + limiter for the active; caps for their neighbours
}

// At tick t inside the block: new bins for the particles whose step ended, and the wake-up of
// inactive particles whose neighbours now need a shorter step.
void GasSystem::block_rebin(std::uint64_t t, std::uint64_t N, double tick, int top) {
  const bool evolve_u = hydro_->options().eos.evolves_u();
  const double T = tick * static_cast<double>(N);
  CollisionlessSet& c = *coll_;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.active[i]) continue;
    int b = bin_for(c.dt_stable[i], T, 0, top);
    while (b < c.bin[i] && t % (N >> b) != 0) ++b;
    start_collisionless_step(i, b, t, N, tick);
  }
  const std::vector<double>& cap = limiter_caps();
  for (std::size_t i = 0; i < gas_.size(); ++i) {
    if (gas_.active[i]) {
      // Smaller steps at any step end; a larger step only when t is a multiple of it.
      int b = bin_for(gas_.dt_stable[i], T, 0, top);
      while (b < gas_.bin[i] && t % (N >> b) != 0) ++b;
      start_particle_step(i, b, t, N, tick);
    } else if (cap[i] < gas_.dt_stable[i]) {
      // Woken by a neighbour: end at the next multiple of the shorter step, and correct the half
      // kick so that the step is a symmetric KDK over its actual length t_end - t_0.
      gas_.dt_stable[i] = cap[i];
      const int b = bin_for(cap[i], T, gas_.bin[i], top);
      const std::uint64_t L = N >> b;
      const std::uint64_t end = (t / L + 1) * L;
      if (end < gas_.tick_end[i]) {
        kdk::half_kick_back(gas_, i, 0.5 * tick * static_cast<double>(gas_.tick_end[i] - end),
                            evolve_u);
        gas_.tick_end[i] = end;
        gas_.bin[i] = static_cast<std::uint8_t>(b);
      }
    }
  }
}

}  // namespace orbita::sim
