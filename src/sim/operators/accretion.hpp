#pragma once
// Accretion of bound gas onto the bodies that have an accretion radius (stars, planets, sinks),
// and, with [sinks], the creation of sink particles from collapsing gas (sinks.hpp), after each
// step. Both conserve mass, momentum and angular momentum (orbital + spin); the ledger records
// the largest change of the totals across any one pass.
#include <cstdint>
#include <optional>

#include "orbita/core/comm.hpp"
#include "orbita/sim/bodies.hpp"
#include "orbita/sim/operator.hpp"
#include "orbita/sim/sinks.hpp"

namespace orbita::sim {

class Accretion final : public Operator {
 public:
  // `sinks` empty: accretion onto the existing bodies only. On several ranks (`comm`) each rank
  // accretes its own gas onto the bodies every rank holds, and the changes of their mass,
  // momentum, mass moment and angular momentum, summed in rank order, are applied to the bodies
  // of the step's start: conserved as on one rank, and the bodies stay the same on every rank.
  // Sinks form from groups gathered over the ranks (create_sink).
  Accretion(double G, std::optional<SinkParams> sinks, BodySet& bodies,
            const par::Comm* comm = nullptr);
  const char* name() const override { return "accretion"; }
  Change after_step(sph::GasState& gas, double t, std::vector<std::string>& messages) override;
  void save(State& st) const override;
  void restore(const State& st) override;
  const AccretionLedger& ledger() const { return ledger_; }

 private:
  bool accrete_distributed(sph::GasState& gas);

  double G_;
  std::optional<SinkParams> sinks_;
  BodySet& bodies_;
  std::uint64_t next_sink_id_ = 1000000;
  AccretionLedger ledger_;
  const par::Comm* comm_ = nullptr;
};

}  // namespace orbita::sim
