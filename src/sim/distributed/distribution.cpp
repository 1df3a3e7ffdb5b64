// The distributed evaluation (distribution.hpp).
#include "distribution.hpp"

#include <string>

#include "decomposition.hpp"
#include "orbita/core/errors.hpp"
#include "particle_rows.hpp"

namespace orbita::sim::dist {

namespace {
constexpr double kHaloFactor = 1.2;  // h headroom of a halo (halo.hpp), x1.5 per widening
constexpr int kMaxRounds = 6;
}  // namespace

void check_distributable(const GasPhysics& p, std::size_t n_collisionless) {
  auto refuse = [](const std::string& what) {
    throw InputError(what +
                     " cannot run on several MPI ranks yet: run it on one rank (without "
                     "mpirun)");
  };
  if (n_collisionless > 0 && p.gravity && p.gravity->across_ranks == RankTree::essential)
    refuse(
        "collisionless particles (dark matter, stars) with [gravity] across_ranks = "
        "\"essential\" (use \"replicated\")");
  if (p.sph.h_mode == sph::HMode::global) refuse("the global smoothing length ([sph] h_mode)");
}

Distribution::Distribution(std::shared_ptr<const par::Comm> comm, const sph::Box& box, int dim,
                           bool clocks, const ParallelOptions& parallel)
    : comm_(std::move(comm)), box_(box), dim_(dim), clocks_(clocks), balancer_(parallel) {}

void Distribution::keep_share(sph::GasState& s) const {
  const MortonFrame f = morton_frame(s, box_, dim_, *comm_, true);
  const std::vector<int> owner = owners(s, f, *comm_, true, clocks_);
  std::vector<std::uint8_t> keep(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) keep[i] = owner[i] == comm_->rank() ? 1 : 0;
  compact(s, keep);
  shrink(s);  // the whole set-up's memory goes back
}

void Distribution::keep_restored_share(sph::GasState& s, const std::vector<double>& counts) const {
  if (counts.size() != static_cast<std::size_t>(comm_->size())) return keep_share(s);
  std::size_t begin = 0, total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    if (static_cast<int>(r) == comm_->rank()) begin = total;
    total += static_cast<std::size_t>(counts[r]);
  }
  if (total != s.size()) throw InputError("checkpoint 'mpi_counts' does not sum to its particles");
  const std::size_t mine =
      static_cast<std::size_t>(counts[static_cast<std::size_t>(comm_->rank())]);
  std::vector<std::uint8_t> keep(s.size(), 0);
  for (std::size_t i = begin; i < begin + mine; ++i) keep[i] = 1;
  compact(s, keep);
  shrink(s);
}

MortonFrame Distribution::migrate(sph::GasState& s, const PhaseTimers& timers) {
  balancer_.update(*comm_, static_cast<double>(totals_.density_pairs + totals_.force_pairs),
                   sph_compute_seconds(timers));
  const MortonFrame f = morton_frame(s, box_, dim_, *comm_, false);
  const std::vector<int> owner = owners(s, f, *comm_, false, clocks_, balancer_.shares());
  const int me = comm_->rank();
  std::vector<std::vector<double>> send(static_cast<std::size_t>(comm_->size())), recv;
  std::vector<std::uint8_t> keep(s.size(), 1);
  stats_.migrated = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (owner[i] == me) continue;
    keep[i] = 0;
    append_row(s, i, clocks_, send[static_cast<std::size_t>(owner[i])]);
    ++stats_.migrated;
  }
  for (const auto& m : send) stats_.doubles_sent += m.size();
  compact(s, keep);
  comm_->exchange(send, recv);
  for (const auto& rows : recv) append_particles(s, rows, clocks_);
  return f;
}

void Distribution::density_and_forces(sph::GasState& s, sph::Hydro& hydro) {
  stats_ = {};
  MortonFrame f;
  {
    auto t = hydro.timers().scope("migrate");
    f = migrate(s, hydro.timers());
  }
  double factor = kHaloFactor;
  for (int round = 1;; ++round) {
    {
      auto t = hydro.timers().scope("halo");
      halo_.attach(s, *comm_, box_, f, hydro.support_radius(), factor, true);
    }
    hydro.density(s);
    totals_.density_pairs += hydro.density_interactions();
    stats_.halo_rounds = round;
    auto t = hydro.timers().scope("halo");
    if (halo_.covers(s, *comm_)) break;
    if (round == kMaxRounds)
      throw RunError("the SPH halo did not cover the smoothing lengths after " +
                     std::to_string(round) + " widenings");
    halo_.detach(s);
    factor *= 1.5;
  }
  {
    auto t = hydro.timers().scope("halo");
    halo_.refresh(s, *comm_);
  }
  hydro.forces(s);
  totals_.force_pairs += hydro.force_interactions();
  stats_.ghosts = halo_.ghosts();
  stats_.copies_sent = halo_.copies_sent();
  stats_.doubles_sent += halo_.copies_sent() * (row_length(s, false) + 6);
  ++totals_.evaluations;
  totals_.ghosts += stats_.ghosts;
  totals_.doubles_sent += stats_.doubles_sent;
  auto t = hydro.timers().scope("halo");
  caps_.clear();
  if (hydro.limiter_caps().size() == s.size()) {
    caps_ = hydro.limiter_caps();
    halo_.return_min(s, *comm_, caps_);
    halo_.detach(s, &caps_);
  } else {
    halo_.detach(s);
  }
}

void Distribution::limiter_pass(sph::GasState& s, sph::Hydro& hydro, double factor,
                                std::vector<double>& cap) {
  auto t = hydro.timers().scope("limiter");
  const MortonFrame f = morton_frame(s, box_, dim_, *comm_, false);
  halo_.attach(s, *comm_, box_, f, hydro.support_radius(), kHaloFactor, false);
  hydro.index(s);
  hydro.limit_timesteps(s, factor, cap);
  halo_.return_min(s, *comm_, cap);
  halo_.detach(s, &cap);
}

}  // namespace orbita::sim::dist
