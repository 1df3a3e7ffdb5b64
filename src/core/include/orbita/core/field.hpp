#pragma once
// Named per-particle fields with units and descriptions. Output (HDF5, VTK) is driven by these
// views, so a new field appears in every file format by adding it to a particle set's view.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "orbita/core/units.hpp"

namespace orbita {

struct FieldInfo {
  std::string name;         // dataset name, GADGET/SWIFT style ("Coordinates", "Density")
  Dimension dim;            // physical dimension, for the units attributes
  std::string description;  // one sentence for the `description` attribute
};

// A read-only view of one field: `components` arrays (1 or 3), element i of component c at
// data[c][i * stride].
struct FieldView {
  FieldInfo info;
  int components = 1;
  std::array<const double*, 3> data{};
  std::size_t stride = 1;

  double at(std::size_t i, int c = 0) const { return data[c][i * stride]; }
};

// One particle type as output sees it: count, ids and fields.
struct ParticleGroupView {
  std::string kind;  // "gas" or "point_masses"
  std::size_t count = 0;
  const std::uint64_t* ids = nullptr;
  std::vector<FieldView> fields;

  const FieldView* find(const std::string& name) const {
    for (const auto& f : fields)
      if (f.info.name == name) return &f;
    return nullptr;
  }
};

// Helpers for building views.
inline FieldView scalar_field(FieldInfo info, const std::vector<double>& v) {
  FieldView f{std::move(info), 1, {v.data(), nullptr, nullptr}, 1};
  return f;
}
inline FieldView vector_field(FieldInfo info, const std::vector<double>& x,
                              const std::vector<double>& y, const std::vector<double>& z) {
  FieldView f{std::move(info), 3, {x.data(), y.data(), z.data()}, 1};
  return f;
}

// The view of a particle set that moves: its ids with Coordinates, Velocities and Masses; the
// caller appends its own fields.
inline ParticleGroupView moving_particles_view(
    std::string kind, std::size_t count, const std::uint64_t* ids, const std::vector<double>& x,
    const std::vector<double>& y, const std::vector<double>& z, const std::vector<double>& vx,
    const std::vector<double>& vy, const std::vector<double>& vz, const std::vector<double>& m) {
  ParticleGroupView g;
  g.kind = std::move(kind);
  g.count = count;
  g.ids = ids;
  g.fields.push_back(vector_field({"Coordinates", dim::length, "Position"}, x, y, z));
  g.fields.push_back(vector_field({"Velocities", dim::velocity, "Velocity"}, vx, vy, vz));
  g.fields.push_back(scalar_field({"Masses", dim::mass, "Particle mass"}, m));
  return g;
}

}  // namespace orbita
