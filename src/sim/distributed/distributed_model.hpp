#pragma once
// The Model face of a gas driver on several ranks (model.hpp): every rank steps its part, and
// what the run loop reads is the whole system's. Outputs: every rank writes its own particles
// to a part file (rank_share()); rank 0 writes the joined file over the parts
// (src/sim/output/rank_parts.cpp). A checkpoint also records 'mpi_counts' (particles per rank)
// so that a run on the same rank count continues bit for bit and another rank count
// re-decomposes. The run summary (exchange_summary()) gives each rank's compute, exchange and
// pair interactions.
#include <memory>

#include "orbita/sim/model.hpp"

namespace orbita::sim {

std::unique_ptr<Model> make_distributed_gas_model(std::unique_ptr<GasSystem> sys);

}  // namespace orbita::sim
