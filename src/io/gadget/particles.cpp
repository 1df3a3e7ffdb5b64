// /PartTypeN of one file part: the datasets of each particle, checked against NumPart_ThisFile.
// Float and double values, u32 and u64 ids are read alike (HDF5 converts them to double and u64,
// exactly). A field that some parts of a multi-file snapshot have and others lack is an error.
#include <fmt/format.h>

#include "gadget/gadget_internal.hpp"

namespace orbita::io::gadget {

namespace {

// The dataset `name` as rows x cols values (cols = 1: a column of `rows`).
std::vector<double> table(const h5::Group& g, const std::string& name, std::uint64_t rows,
                          int cols) {
  std::vector<hsize_t> dims;
  std::vector<double> v = g.read_doubles(name, &dims);
  const bool column = cols == 1 && dims.size() == 1;
  const bool matrix = dims.size() == 2 && dims[1] == static_cast<hsize_t>(cols);
  if (dims.empty() || dims[0] != rows)
    g.fail(fmt::format("dataset {} has {} rows, NumPart_ThisFile says {}", name,
                       dims.empty() ? 0 : dims[0], rows));
  if (!column && !matrix)
    g.fail(fmt::format("dataset {} has {} dimensions, expected {} x {}", name, dims.size(), rows,
                       cols));
  return v;
}

// The first of `names` that `g` has, or "".
std::string first_of(const h5::Group& g, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (g.has(n)) return n;
  return {};
}

// Appends an optional column; `had` = the field was there in the parts read before.
void append_optional(const h5::Group& g, std::initializer_list<const char*> names,
                     std::uint64_t rows, std::size_t before, std::vector<double>& out,
                     std::string* which = nullptr) {
  const std::string name = first_of(g, names);
  const bool had = !out.empty() || (before == 0);
  if (name.empty()) {
    if (!out.empty())
      g.fail(fmt::format("missing dataset {} (the other parts of the snapshot have it)",
                         *names.begin()));
    return;
  }
  if (!had) g.fail(fmt::format("dataset {} is here but not in the earlier parts", name));
  const std::vector<double> v = table(g, name, rows, 1);
  out.insert(out.end(), v.begin(), v.end());
  if (which) *which = name;
}

}  // namespace

void read_particles(const h5::Group& root, int type, std::uint64_t rows, double table_mass,
                    GadgetParticles& out) {
  const std::string group = fmt::format("PartType{}", type);
  if (rows == 0) return;
  const h5::Group g = root.open_group(group);
  const std::size_t before = out.count;

  const std::vector<std::uint64_t> ids = g.read_u64("ParticleIDs");
  if (ids.size() != rows)
    g.fail(fmt::format("dataset ParticleIDs has {} entries, NumPart_ThisFile says {}", ids.size(),
                       rows));
  out.ids.insert(out.ids.end(), ids.begin(), ids.end());
  const std::vector<double> pos = table(g, "Coordinates", rows, 3);
  out.pos.insert(out.pos.end(), pos.begin(), pos.end());
  const std::vector<double> vel = table(g, "Velocities", rows, 3);
  out.vel.insert(out.vel.end(), vel.begin(), vel.end());
  if (g.has("Masses")) {
    const std::vector<double> m = table(g, "Masses", rows, 1);
    out.mass.insert(out.mass.end(), m.begin(), m.end());
  } else if (table_mass > 0) {
    out.mass.insert(out.mass.end(), rows, table_mass);
  } else {
    g.fail(fmt::format("missing dataset Masses, and /Header MassTable[{}] is 0", type));
  }
  if (type == 0) {
    append_optional(g, {"InternalEnergy", "InternalEnergies"}, rows, before, out.u);
    append_optional(g, {"SmoothingLength", "SmoothingLengths"}, rows, before, out.h,
                    &out.h_dataset);
    append_optional(g, {"Density", "Densities"}, rows, before, out.rho);
  }
  append_optional(g, {"Softenings"}, rows, before, out.softening);
  if (type == 5) {
    append_optional(g, {"Radius"}, rows, before, out.radius);
    if (g.has("Names")) {
      const std::vector<std::string> names = g.read_strings("Names");
      if (names.size() != rows)
        g.fail(fmt::format("dataset Names has {} entries, NumPart_ThisFile says {}", names.size(),
                           rows));
      out.names.insert(out.names.end(), names.begin(), names.end());
    }
  }
  out.count += rows;
}

}  // namespace orbita::io::gadget
