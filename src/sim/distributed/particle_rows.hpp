#pragma once
// Gas particles as rows of doubles for messages between ranks: the id's bits, every double array
// in use (GasState::named_arrays, the same list on every rank of a run), the active flag, and
// with `clocks` (individual time steps) the bin and the block clock (exact below 2^53).
#include <cstddef>
#include <vector>

#include "orbita/sph/gas_state.hpp"

namespace orbita::sim::dist {

std::size_t row_length(const sph::GasState& s, bool clocks);
void append_row(const sph::GasState& s, std::size_t i, bool clocks, std::vector<double>& out);
// Appends the rows of `rows` (whole rows of row_length(s, clocks)) as new particles of s.
void append_particles(sph::GasState& s, const std::vector<double>& rows, bool clocks);
// Removes the particles with keep[i] == 0, the others keeping their order.
void compact(sph::GasState& s, const std::vector<std::uint8_t>& keep);
// Returns the arrays' spare capacity (after a rank kept its part of a whole set-up).
void shrink(sph::GasState& s);

}  // namespace orbita::sim::dist
