// The gathering Model of a distributed gas driver (distributed_model.hpp).
#include "distributed_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "distribution.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {

namespace {

constexpr std::size_t kFields = 15;  // id bits and the 14 output fields of GasParticles

class DistributedGasModel final : public Model {
 public:
  explicit DistributedGasModel(std::unique_ptr<GasSystem> sys)
      : sys_(std::move(sys)), comm_(sys_->distribution()->comm()) {}

  double time() const override { return sys_->time(); }
  double dt() const override { return sys_->next_dt(); }
  void step(double t_max) override { sys_->step(t_max); }
  GasParticles gas() const override;
  PointMasses bodies() const override { return sys_->bodies(); }
  // The same on every rank (replicated): rank 0's are those written.
  CollisionlessParticles collisionless(CollisionlessType t) const override {
    return sys_->collisionless().of(t);
  }
  std::optional<Fault> find_fault() const override {
    auto f = sim::find_fault(gas_fields_of(sys_->gas()), sys_->bodies());
    if (!comm_.any(f.has_value())) return std::nullopt;
    if (f) return f;
    Fault other;
    other.field = "state (on another MPI rank)";
    other.value = NAN;
    return other;
  }
  Domain domain() const override { return sys_->domain(); }
  Conserved diagnostics() const override { return sys_->conserved(); }
  std::vector<std::string> take_messages() override { return sys_->take_messages(); }
  const PhaseTimers& timers() const override { return sys_->timers(); }
  std::uint64_t particle_steps() const override { return comm_.sum(sys_->particle_updates()); }
  std::size_t particle_count() const override {
    return comm_.sum(sys_->gas().size()) + sys_->collisionless().size() + sys_->bodies().size();
  }
  std::string exchange_summary() const override;
  State save() const override { return save_snapshot().owned; }
  StateSnapshot save_snapshot() const override;
  void restore(const State& s) override { sys_->restore(s); }
  std::optional<RankShare> rank_share() const override;

 private:
  std::string totals_line(const dist::ExchangeTotals& tot, double compute, double exchange) const;
  std::string operators_line() const {
    const std::string s = sys_->operators_ranks_summary();  // collective
    return s.empty() ? s : "\norbita: " + s;
  }

  std::unique_ptr<GasSystem> sys_;
  const par::Comm& comm_;
};

GasParticles DistributedGasModel::gas() const {
  const sph::GasState& s = sys_->gas();
  std::vector<double> mine;
  mine.reserve(s.size() * kFields);
  for (std::size_t i = 0; i < s.size(); ++i) {
    double id;
    std::memcpy(&id, &s.id[i], sizeof id);
    const double row[kFields] = {id,      s.x[i],  s.y[i],   s.z[i],  s.vx[i],
                                 s.vy[i], s.vz[i], s.ax[i],  s.ay[i], s.az[i],
                                 s.m[i],  s.h[i],  s.rho[i], s.P[i],  s.u[i]};
    mine.insert(mine.end(), row, row + kFields);
  }
  std::vector<double> all;
  std::vector<int> counts;
  comm_.gather(mine, all, counts);
  GasParticles g;
  const std::size_t n = all.size() / kFields;
  g.resize(n);
  std::vector<double>* f[14] = {&g.x,  &g.y,  &g.z, &g.vx, &g.vy,  &g.vz, &g.ax,
                                &g.ay, &g.az, &g.m, &g.h,  &g.rho, &g.P,  &g.u};
  for (std::size_t k = 0; k < n; ++k) {
    const double* r = &all[k * kFields];
    std::memcpy(&g.id[k], &r[0], sizeof r[0]);
    for (std::size_t c = 0; c < 14; ++c) (*f[c])[k] = r[1 + c];
  }
  return g;
}

// Every rank's particle arrays concatenated in rank order on rank 0 (the other entries are the
// same on every rank: rank 0's), with the particles per rank as 'mpi_counts'.
StateSnapshot DistributedGasModel::save_snapshot() const {
  const State local = sys_->save();
  StateSnapshot out;
  std::vector<double> all;
  std::vector<int> counts;
  for (const auto& [key, values] : local) {
    if (key.rfind("sph_", 0) != 0) {
      if (comm_.root()) out.owned[key] = values;
      continue;
    }
    comm_.gather(values, all, counts);
    if (comm_.root()) out.owned[key] = std::move(all);
  }
  double n = static_cast<double>(sys_->gas().size());
  comm_.gather(std::span<const double>(&n, 1), all, counts);
  if (comm_.root()) out.owned["mpi_counts"] = std::move(all);
  return out;
}

// The per-particle entries are the gas's ("sph_"), as the gather above takes them.
std::optional<RankShare> DistributedGasModel::rank_share() const {
  RankShare r;
  r.gas = gas_view_of(sys_->gas());
  StateSnapshot all = sys_->save_snapshot();
  auto split = [&r](auto& from, auto member) {
    for (auto& [key, values] : from) {
      StateSnapshot& to = key.rfind("sph_", 0) == 0 ? r.particles : r.shared;
      (to.*member)[key] = std::move(values);
    }
  };
  split(all.owned, &StateSnapshot::owned);
  split(all.borrowed, &StateSnapshot::borrowed);
  return r;
}

// One line per rank: its own particles now, its compute and exchange times and its SPH pair
// interactions over the run (the work its share of the keys held).
std::string DistributedGasModel::totals_line(const dist::ExchangeTotals& tot, double compute,
                                             double exchange) const {
  const double mine[5] = {static_cast<double>(sys_->gas().size()), compute, exchange,
                          static_cast<double>(tot.density_pairs),
                          static_cast<double>(tot.force_pairs)};
  std::vector<double> all;
  std::vector<int> counts;
  comm_.allgather(mine, all, counts);
  std::string out;
  const dist::Balancer& b = sys_->distribution()->balancer();
  if (b.mode() == Balance::measured) {
    std::string shares = "equal";
    if (!b.shares().empty()) {
      shares.clear();
      for (double f : b.shares()) shares += fmt::format("{}{:.3f}", shares.empty() ? "" : " ", f);
    }
    out += fmt::format(
        "\norbita: balance by measured speed: {} new cut(s), shares {}, predicted imbalance {:.3f} "
        "when last measured",
        b.rebalances(), shares, b.predicted_imbalance());
  }
  for (std::size_t r = 0; r + 4 < all.size(); r += 5)
    out += fmt::format(
        "\norbita:   rank {}: {:.0f} particles, compute {:.3g} s, exchange {:.3g} s, {:.4g} "
        "density and {:.4g} force pair interactions over the run",
        r / 5, all[r], all[r + 1], all[r + 2], all[r + 3], all[r + 4]);
  return out;
}

// Summed over the ranks: the halo fraction (ghosts per own particle), the volume sent and the
// particles that changed rank in the last evaluation.
std::string DistributedGasModel::exchange_summary() const {
  const dist::ExchangeStats& st = sys_->distribution()->stats();
  double v[5] = {static_cast<double>(sys_->gas().size()), static_cast<double>(st.ghosts),
                 static_cast<double>(st.doubles_sent), static_cast<double>(st.migrated),
                 static_cast<double>(st.halo_rounds)};
  comm_.sum_exact(std::span<double>(v, 4));
  v[4] = comm_.max(v[4]);
  const dist::ExchangeTotals& tot = sys_->distribution()->totals();
  double run[3] = {static_cast<double>(tot.ghosts), static_cast<double>(tot.doubles_sent),
                   static_cast<double>(tot.evaluations)};
  comm_.sum_exact(std::span<double>(run, 2));
  const double evals = std::max(run[2], 1.0);
  // The run's time split: compute (every phase but the exchanges) and the exchanges, whose time
  // on the rank that waits least is the transfer itself and the rest on the others waiting for
  // the slowest rank (imbalance).
  double exchange = 0, total = sys_->timers().total();
  for (const auto& [name, secs] : sys_->timers().phases())
    if (name == "migrate" || name == "halo") exchange += secs;
  const double compute = total - exchange;
  double sums[2] = {compute, exchange};
  comm_.sum_ordered(sums);
  const double p = comm_.size();
  const double max_compute = comm_.max(compute), min_exchange = comm_.min(exchange);
  const double mean_total = (sums[0] + sums[1]) / p;
  const std::string totals = fmt::format(
      "last step on {} ranks: {:.0f} ghosts for {:.0f} particles (halo fraction {:.3f}), "
      "{:.3g} MB sent ({:.0f} B per particle), {:.0f} particles migrated, {:.0f} halo pass(es)\n"
      "orbita: over the run's {:.0f} evaluations: {:.0f} ghosts and {:.3g} MB sent per evaluation "
      "(mean)\n"
      "orbita: time per rank over the run: compute {:.3g} s (mean; slowest {:.3g} s), exchange "
      "{:.3g} s ({:.1f} %), waiting for the slowest rank {:.3g} s ({:.1f} %)",
      comm_.size(), v[1], v[0], v[1] / std::max(v[0], 1.0), v[2] * 8 / 1e6,
      v[2] * 8 / std::max(v[0], 1.0), v[3], v[4], run[2], run[0] / evals, run[1] * 8 / 1e6 / evals,
      sums[0] / p, max_compute, min_exchange, 100 * min_exchange / std::max(mean_total, 1e-300),
      sums[1] / p - min_exchange,
      100 * (sums[1] / p - min_exchange) / std::max(mean_total, 1e-300));
  // Both are collective: called in one order on every rank, not within one expression.
  const std::string ranks = totals_line(tot, compute, exchange);
  return totals + ranks + operators_line();
}

}  // namespace

std::unique_ptr<Model> make_distributed_gas_model(std::unique_ptr<GasSystem> sys) {
  return std::make_unique<DistributedGasModel>(std::move(sys));
}

}  // namespace orbita::sim
