#pragma once
// The gas driver on several ranks (gas_system.hpp): each rank owns the particles of its range of
// Morton keys (decomposition.hpp) and evaluates them with a halo of the others' (halo.hpp).
// Particles migrate to their new owner at every evaluation. With individual time steps the
// ghosts are the neighbours of the active particles (active or not, at their predicted state),
// and the limiter caps found for ghosts go back to their owners. Self-gravity, the point masses
// (planets, stars, sinks) and accretion are in their operators. Collisionless particles are
// replicated on every rank (self-gravity shares their solve). The global h, and collisionless
// particles with locally essential trees, are not distributed yet: check_distributable()
// refuses them by name.
#include <cstdint>
#include <memory>
#include <vector>

#include "balance.hpp"
#include "halo.hpp"
#include "orbita/core/comm.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sph/hydro.hpp"

namespace orbita::sim::dist {

// Throws InputError naming the first physics the distributed driver does not support.
void check_distributable(const GasPhysics& p, std::size_t n_collisionless);

// What the last evaluation exchanged (this rank's figures).
struct ExchangeStats {
  std::uint64_t migrated = 0;     // own particles sent to another rank
  std::uint64_t ghosts = 0;       // copies received
  std::uint64_t copies_sent = 0;  // copies sent, summed over destinations
  std::uint64_t doubles_sent = 0;
  int halo_rounds = 0;  // attach + density passes (1 unless a halo had to widen)
};

// Summed over a run's evaluations (this rank's figures).
struct ExchangeTotals {
  std::uint64_t evaluations = 0, ghosts = 0, doubles_sent = 0;
  // SPH pair interactions of the own particles (every density pass, its iterations included,
  // and the forces): the work that the decomposition shares out.
  std::uint64_t density_pairs = 0, force_pairs = 0;
};

class Distribution {
 public:
  // `clocks`: individual time steps (the block clocks travel with migrating particles).
  Distribution(std::shared_ptr<const par::Comm> comm, const sph::Box& box, int dim, bool clocks,
               const ParallelOptions& parallel = {});
  const par::Comm& comm() const { return *comm_; }
  const Balancer& balancer() const { return balancer_; }

  // s holds every particle, the same on every rank (a set-up's): keeps this rank's.
  void keep_share(sph::GasState& s) const;
  // s holds a whole checkpoint's particles: keeps the block written by this rank when the
  // checkpoint was written by as many ranks (`counts`, per rank; so that the run continues bit
  // for bit), else this rank's share of the decomposition.
  void keep_restored_share(sph::GasState& s, const std::vector<double>& counts) const;
  // Density and forces of the own particles: migration to the owners, the halo (widened until
  // it covers every kernel support), the density pass, the ghosts' refresh, the forces, and the
  // halo's removal. s ends with own particles only, in the hydro's tree order.
  void density_and_forces(sph::GasState& s, sph::Hydro& hydro);
  // With individual time steps: the limiter caps of the last forces() for the own particles,
  // with those other ranks found for them (Hydro::limiter_caps; empty otherwise).
  const std::vector<double>& force_caps() const { return caps_; }
  // Hydro::limit_timesteps over the own particles and a fresh halo (their dt_stable as now):
  // cap for the own particles, the other ranks' caps included. Permutes s into tree order.
  void limiter_pass(sph::GasState& s, sph::Hydro& hydro, double factor, std::vector<double>& cap);
  const ExchangeStats& stats() const { return stats_; }
  const ExchangeTotals& totals() const { return totals_; }

 private:
  // Returns the frame of the cut (the same before and after: particles only change rank).
  MortonFrame migrate(sph::GasState& s, const PhaseTimers& timers);

  std::shared_ptr<const par::Comm> comm_;
  sph::Box box_;
  int dim_;
  bool clocks_;
  Halo halo_;
  Balancer balancer_;
  std::vector<double> caps_;
  ExchangeStats stats_;
  ExchangeTotals totals_;
};

}  // namespace orbita::sim::dist
