#pragma once
// The Model face of a gas driver on several ranks (model.hpp): every rank steps its part, and
// what the run loop reads is the whole system's. Snapshots and checkpoints are gathered to rank
// 0 in rank order (the fallback design of the MPI issue: rank 0 holds one copy of the output
// fields, 120 B per particle, or a checkpoint's ~250 B, while it writes), so that every output file
// has exactly the one-rank layout; a checkpoint also records 'mpi_counts' (particles per rank) so
// that a run on the same rank count continues bit for bit and another rank count re-decomposes.
#include <memory>

#include "orbita/sim/model.hpp"

namespace orbita::sim {

std::unique_ptr<Model> make_distributed_gas_model(std::unique_ptr<GasSystem> sys);

}  // namespace orbita::sim
