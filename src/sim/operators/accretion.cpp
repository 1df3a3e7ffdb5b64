#include "accretion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"

namespace orbita::sim {

Accretion::Accretion(double G, std::optional<SinkParams> sinks, BodySet& bodies,
                     const par::Comm* comm)
    : G_(G), sinks_(std::move(sinks)), bodies_(bodies), comm_(comm) {}

namespace {

// A body's extensive quantities: mass, momentum, mass moment M x, angular momentum about the
// origin (orbital and spin), which absorbing gas changes additively.
constexpr std::size_t kExtensive = 10;
void extensive(const BodySet& b, std::size_t k, double* e) {
  const PointMasses& p = b.points;
  const Vec3 P = p.mass[k] * p.vel[k], X = p.mass[k] * p.pos[k];
  const Vec3 L = p.pos[k].cross(P) + b.spin[k];
  e[0] = p.mass[k];
  for (int a = 0; a < 3; ++a) e[1 + a] = P[a], e[4 + a] = X[a], e[7 + a] = L[a];
}

}  // namespace

// Each rank's gas onto the bodies every rank holds: the changes of their extensive quantities,
// summed in rank order, applied to the bodies of the start. Returns whether any body changed.
bool Accretion::accrete_distributed(sph::GasState& gas) {
  const BodySet before = bodies_;
  const std::size_t nb = bodies_.size();
  accrete(gas, bodies_, G_);
  std::vector<double> d(kExtensive * nb);
  for (std::size_t k = 0; k < nb; ++k) {
    double e0[kExtensive], e1[kExtensive];
    extensive(before, k, e0);
    extensive(bodies_, k, e1);
    for (std::size_t q = 0; q < kExtensive; ++q) d[kExtensive * k + q] = e1[q] - e0[q];
  }
  comm_->sum_ordered(d);
  bodies_ = before;
  bool changed = false;
  for (std::size_t k = 0; k < nb; ++k) {
    const double* dk = &d[kExtensive * k];
    if (dk[0] == 0) continue;
    double e[kExtensive];
    extensive(before, k, e);
    const double M = e[0] + dk[0];
    const Vec3 P(e[1] + dk[1], e[2] + dk[2], e[3] + dk[3]);
    const Vec3 X(e[4] + dk[4], e[5] + dk[5], e[6] + dk[6]);
    const Vec3 L(e[7] + dk[7], e[8] + dk[8], e[9] + dk[9]);
    PointMasses& p = bodies_.points;
    p.mass[k] = M;
    p.pos[k] = X / M;
    p.vel[k] = P / M;
    bodies_.spin[k] = L - p.pos[k].cross(P);
    changed = true;
  }
  return changed;
}

namespace {

// The totals of mass and angular momentum over every rank's gas and the bodies (counted once).
void add_totals(const sph::GasState& gas, const BodySet& bodies, bool with_bodies,
                std::vector<double>& out) {
  const Conserved c = with_bodies ? kinematic_totals(gas, bodies) : kinematic_totals(gas, {});
  out.insert(out.end(),
             {c.mass, c.angular_momentum.x(), c.angular_momentum.y(), c.angular_momentum.z()});
}

}  // namespace

Change Accretion::after_step(sph::GasState& gas, double t, std::vector<std::string>& messages) {
  const bool ranks = comm_ && comm_->size() > 1;
  const bool with_bodies = !ranks || comm_->root();
  std::vector<double> totals;  // before and after: M, L
  add_totals(gas, bodies_, with_bodies, totals);
  const std::size_t n_before = gas.size();
  Change c;
  c.body_masses = ranks ? accrete_distributed(gas) : accrete(gas, bodies_, G_) > 0;
  if (sinks_) {
    const std::string made = create_sink(gas, bodies_, *sinks_, next_sink_id_, comm_);
    if (!made.empty()) {
      ++next_sink_id_;
      messages.push_back(fmt::format("t = {:.6f}: {}", t, made));
      c.body_masses = true;
    }
  }
  // Bodies change only when gas went into them, on every rank alike (their changes are sums).
  if (!c.body_masses) return c;
  add_totals(gas, bodies_, with_bodies, totals);
  std::vector<double> removed{static_cast<double>(n_before - gas.size())};
  if (ranks) {
    comm_->sum_ordered(totals);
    comm_->sum_exact(removed);
  }
  c.gas = removed[0] > 0;
  ++ledger_.events;
  ledger_.accreted += static_cast<std::uint64_t>(removed[0]);
  const Vec3 dL(totals[5] - totals[1], totals[6] - totals[2], totals[7] - totals[3]);
  ledger_.max_mass_change = std::max(ledger_.max_mass_change, std::abs(totals[4] - totals[0]));
  ledger_.max_L_change = std::max(ledger_.max_L_change, dL.norm());
  return c;
}

void Accretion::save(State& st) const {
  st["sinks_next_id"] = {static_cast<double>(next_sink_id_)};
}

void Accretion::restore(const State& st) {
  const auto it = st.find("sinks_next_id");
  if (it == st.end() || it->second.size() != 1)
    throw InputError("checkpoint lacks 'sinks_next_id' (the sink id counter)");
  next_sink_id_ = static_cast<std::uint64_t>(it->second[0]);
}

}  // namespace orbita::sim
