// Writes GADGET/SWIFT-layout snapshots (readable unchanged by h5py, yt's Gadget HDF5 frontend and
// SPLASH's gadget_hdf5 reader).
#include <fmt/format.h>

#include "checkpoint/checkpoint_group.hpp"
#include "h5/h5.hpp"
#include "h5/seal.hpp"
#include "orbita/io/atomic_file.hpp"
#include "orbita/io/snapshot.hpp"
#include "snapshot/parts_internal.hpp"
#include "snapshot/units_group.hpp"

namespace orbita::io {

namespace {

// A field's rows are made one chunk at a time (h5::Group::write_rows): writing a snapshot holds
// no copy of a particle array.
void write_field(const h5::Group& g, const FieldView& f, std::size_t n, const UnitSystem& u) {
  const int c = f.components;
  std::vector<hsize_t> dims{n};
  if (c > 1) dims.push_back(static_cast<hsize_t>(c));
  g.write_rows(f.info.name, dims,
               h5::Group::DoubleRows([&f, c](hsize_t first, hsize_t count, double* out) {
                 for (hsize_t i = first; i < first + count; ++i)
                   for (int k = 0; k < c; ++k) *out++ = f.at(i, k);
               }));
  write_dataset_units(g, f.info.name, f.info.dim, f.info.description, u);
}

// `joined`: the group's datasets are virtual, joining the part files' (parts.hpp).
void write_group(const h5::Group& root, const char* name, const ParticleGroupView& v,
                 const std::vector<std::string>& names, const UnitSystem& u,
                 const JoinedParts* joined = nullptr) {
  h5::Group g = root.create_group(name);
  const std::size_t n = v.count;
  const std::uint64_t* ids = v.ids;  // none: written as zeros
  auto sources = [&](const std::string& field) {
    std::vector<h5::Group::VirtualSource> out;
    for (std::size_t k = 0; k < joined->files.size(); ++k)
      out.push_back({joined->files[k], std::string(name) + "/" + field, joined->parts[k].gas});
    return out;
  };
  if (joined)
    g.write_virtual("ParticleIDs", {}, true, sources("ParticleIDs"));
  else
    g.write_rows("ParticleIDs", {n},
                 h5::Group::U64Rows([ids](hsize_t first, hsize_t count, std::uint64_t* out) {
                   for (hsize_t i = first; i < first + count; ++i) *out++ = ids ? ids[i] : 0;
                 }));
  g.dataset_attr("ParticleIDs", "units", "1");
  g.dataset_attr("ParticleIDs", "description", "Unique particle identifier");
  for (const auto& f : v.fields) {
    if (!joined) {
      write_field(g, f, n, u);
      continue;
    }
    std::vector<hsize_t> dims;
    if (f.components > 1) dims.push_back(static_cast<hsize_t>(f.components));
    g.write_virtual(f.info.name, dims, false, sources(f.info.name));
    write_dataset_units(g, f.info.name, f.info.dim, f.info.description, u);
  }
  if (!names.empty()) {
    g.write_strings("Names", names);
    g.dataset_attr("Names", "units", "1");
    g.dataset_attr("Names", "description", "Name of each point mass, as in the scene");
  }
}

// Fields the output contract promises for gas even when a run has none: empty datasets.
ParticleGroupView complete_gas(ParticleGroupView v) {
  static const GasParticles empty;  // immutable, only to borrow field metadata
  if (v.count == 0) {
    ParticleGroupView e = empty.view();
    return e;
  }
  return v;
}

}  // namespace

void write_snapshot_file(const std::filesystem::path& path, const SnapshotContent& s,
                         const SnapshotFiles& files) {
  AtomicFile out(path);
  {
    h5::File f = h5::File::create(out.temp_path(), /*sealed=*/true);
    h5::Group root(f);
    const ParticleGroupView gas = complete_gas(s.gas);
    ParticleGroupView points = s.points;
    if (points.count == 0 && points.fields.empty()) points = PointMasses{}.view();

    h5::Group header = root.create_group("Header");
    std::vector<std::uint32_t> npart(6, 0), high(6, 0);
    auto count = [&](int type, std::size_t n) {
      npart[type] = static_cast<std::uint32_t>(n & 0xffffffffu);
      high[type] = static_cast<std::uint32_t>(static_cast<std::uint64_t>(n) >> 32);
    };
    const std::uint64_t gas_here = files.joined ? files.gas_total : gas.count;
    count(0, files.gas_total);
    count(1, s.dark_matter.count);
    count(4, s.stars.count);
    count(5, points.count);
    header.attr_u32("NumPart_Total", npart);
    count(0, gas_here);
    header.attr_u32("NumPart_ThisFile", npart);
    header.attr_u32("NumPart_Total_HighWord", high);
    header.attr("MassTable", std::vector<double>(6, 0.0));
    header.attr("Time", s.time);
    header.attr("Redshift", 0.0);
    header.attr("BoxSize", s.box_size);
    header.attr_i32("NumFilesPerSnapshot", files.count);
    if (files.joined) header.attr("PartFiles", part_list(*files.joined));
    header.attr("Omega0", 0.0);
    header.attr("OmegaLambda", 0.0);
    header.attr("HubbleParam", 1.0);
    for (const char* flag : {"Flag_Sfr", "Flag_Cooling", "Flag_Feedback", "Flag_StellarAge",
                             "Flag_Metals", "Flag_Entropy_ICs"})
      header.attr_i32(flag, 0);
    header.attr_i32("Flag_DoublePrecision", 1);
    header.attr_i32("Dimension", s.domain.dim);
    header.attr("BoxLo", std::vector<double>(s.domain.lo.begin(), s.domain.lo.end()));
    header.attr("BoxHi", std::vector<double>(s.domain.hi.begin(), s.domain.hi.end()));
    header.attr_u32("Periodic", {s.domain.periodic[0], s.domain.periodic[1], s.domain.periodic[2]});
    header.attr("Step", static_cast<std::int64_t>(s.step));
    header.attr("SnapshotIndex", static_cast<std::int64_t>(s.index));
    header.attr("Code", std::string("Orbita"));
    header.attr("TimeDisplay", s.units.display_time(s.time));
    header.attr("TimeDisplayUnit", s.units.display_time_label);

    write_units_group(root, s.units);

    h5::Group params = root.create_group("Parameters");
    for (const auto& [k, v] : s.parameters) params.attr(k, v);
    params.attr("resolved_scene_toml", s.scene_toml);

    write_group(root, kGasGroup, gas, {}, s.units, files.joined);
    if (s.dark_matter.count > 0) write_group(root, kDarkMatterGroup, s.dark_matter, {}, s.units);
    if (s.stars.count > 0) write_group(root, kStarGroup, s.stars, {}, s.units);
    write_group(root, kPointMassGroup, points, s.point_names, s.units);

    const PartEntries parts = files.joined ? checkpoint_sources(*files.joined) : PartEntries{};
    if (!s.checkpoint.empty() || !parts.empty()) write_checkpoint_group(root, s.checkpoint, parts);
    f.flush();
  }
  h5::seal(out.temp_path());  // the file is closed: checksum it before it is renamed in place
  out.commit();
}

void write_snapshot(const std::filesystem::path& path, const SnapshotContent& s) {
  write_snapshot_file(path, s, SnapshotFiles{1, s.gas.count, nullptr});
}

}  // namespace orbita::io
