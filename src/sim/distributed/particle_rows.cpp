// Packing gas particles into rows of doubles and back (particle_rows.hpp).
#include "particle_rows.hpp"

#include <cstring>

#include "orbita/core/errors.hpp"

namespace orbita::sim::dist {

namespace {

double id_bits(std::uint64_t id) {
  double d;
  std::memcpy(&d, &id, sizeof d);
  return d;
}

std::uint64_t id_of(double d) {
  std::uint64_t id;
  std::memcpy(&id, &d, sizeof id);
  return id;
}

}  // namespace

std::size_t row_length(const sph::GasState& s, bool clocks) {
  return 2 + s.named_arrays().size() + (clocks ? 3 : 0);
}

void append_row(const sph::GasState& s, std::size_t i, bool clocks, std::vector<double>& out) {
  out.push_back(id_bits(s.id[i]));
  for (const auto& [name, a] : s.named_arrays()) out.push_back((*a)[i]);
  out.push_back(s.active[i]);
  if (!clocks) return;
  out.push_back(s.bin[i]);
  out.push_back(static_cast<double>(s.tick_begin[i]));
  out.push_back(static_cast<double>(s.tick_end[i]));
}

void append_particles(sph::GasState& s, const std::vector<double>& rows, bool clocks) {
  const std::size_t len = row_length(s, clocks), n0 = s.size();
  if (rows.size() % len) throw RunError("a message of gas particles has a partial row");
  const std::size_t add = rows.size() / len;
  s.resize(n0 + add);
  if (clocks) {  // resize() keeps an empty optional array empty (a rank that had no particles)
    s.bin.resize(n0 + add, 0);
    s.tick_begin.resize(n0 + add, 0);
    s.tick_end.resize(n0 + add, 0);
  }
  auto arrays = s.named_arrays();
  const std::size_t na = arrays.size();
  for (std::size_t k = 0; k < add; ++k) {
    const double* r = &rows[k * len];
    const std::size_t i = n0 + k;
    s.id[i] = id_of(r[0]);
    for (std::size_t f = 0; f < na; ++f) (*arrays[f].second)[i] = r[1 + f];
    s.active[i] = static_cast<std::uint8_t>(r[1 + na]);
    if (!clocks) continue;
    s.bin[i] = static_cast<std::uint8_t>(r[2 + na]);
    s.tick_begin[i] = static_cast<std::uint64_t>(r[3 + na]);
    s.tick_end[i] = static_cast<std::uint64_t>(r[4 + na]);
  }
}

namespace {
template <class T>
void compact_array(std::vector<T>& a, const std::vector<std::uint8_t>& keep) {
  if (a.size() != keep.size()) return;
  std::size_t w = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[w++] = a[i];
  a.resize(w);
}
}  // namespace

void compact(sph::GasState& s, const std::vector<std::uint8_t>& keep) {
  for (auto& [name, a] : s.named_arrays()) compact_array(*a, keep);
  compact_array(s.id, keep);
  compact_array(s.active, keep);
  compact_array(s.bin, keep);
  compact_array(s.tick_begin, keep);
  compact_array(s.tick_end, keep);
  compact_array(s.halo, keep);
}

void shrink(sph::GasState& s) {
  for (auto& [name, a] : s.named_arrays()) a->shrink_to_fit();
  s.id.shrink_to_fit();
  s.active.shrink_to_fit();
  s.bin.shrink_to_fit();
  s.tick_begin.shrink_to_fit();
  s.tick_end.shrink_to_fit();
}

}  // namespace orbita::sim::dist
