// Reads snapshots written by write_snapshot.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <regex>

#include "h5/h5.hpp"
#include "orbita/core/collisionless.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/snapshot.hpp"
#include "snapshot/parts_internal.hpp"
#include "snapshot/units_group.hpp"

namespace orbita::io {

namespace {

// Columns of the fields the writer knows (consumers index them up to these): name -> components.
int expected_components(const std::string& field) {
  static const std::map<std::string, int> known = [] {
    std::map<std::string, int> m;
    static const GasParticles gas;
    static const PointMasses points;
    static const CollisionlessParticles collisionless;
    for (const ParticleGroupView& v :
         {gas.view(), points.view(), collisionless.view(CollisionlessType::stars)})
      for (const FieldView& f : v.fields) m[f.info.name] = f.components;
    return m;
  }();
  const auto it = known.find(field);
  return it == known.end() ? 0 : it->second;
}

ParticleGroup read_group(const h5::Group& root, const char* name) {
  ParticleGroup out;
  if (!root.has(name)) return out;
  h5::Group g = root.open_group(name);
  out.ids = g.read_u64("ParticleIDs");
  out.count = out.ids.size();
  for (const auto& child : g.children()) {
    if (child == "ParticleIDs") continue;
    if (child == "Names") {
      out.names = g.read_strings("Names");
      continue;
    }
    Dataset d;
    std::vector<hsize_t> dims;
    d.values = g.read_doubles(child, &dims);
    if (dims.empty() || dims[0] != out.count)
      g.fail(fmt::format("dataset {} has {} rows, expected {}", child, dims.empty() ? 0 : dims[0],
                         out.count));
    // A field is a column or up to three (FieldView): anything else is not ours.
    if (dims.size() > 2 || (dims.size() == 2 && (dims[1] < 1 || dims[1] > 3)))
      g.fail(fmt::format("dataset {} has shape {}, expected {} x 1, 2 or 3", child,
                         fmt::join(dims, " x "), out.count));
    d.components = dims.size() > 1 ? static_cast<int>(dims[1]) : 1;
    const int expected = expected_components(child);
    if (expected != 0 && d.components != expected)
      g.fail(fmt::format("dataset {} has {} columns, expected {}", child, d.components, expected));
    d.info.name = child;
    d.units = g.dataset_attr_string(child, "units");
    d.info.description = g.dataset_attr_string(child, "description");
    d.cgs_conversion = g.dataset_attr_double(child, "cgs_conversion");
    d.info.dim.length = static_cast<int>(g.dataset_attr_double(child, "U_L exponent"));
    d.info.dim.mass = static_cast<int>(g.dataset_attr_double(child, "U_M exponent"));
    d.info.dim.time = static_cast<int>(g.dataset_attr_double(child, "U_t exponent"));
    out.fields.push_back(std::move(d));
  }
  return out;
}

}  // namespace

const Dataset* ParticleGroup::find(const std::string& name) const {
  for (const auto& f : fields)
    if (f.info.name == name) return &f;
  return nullptr;
}

ParticleGroupView ParticleGroup::view(const std::string& kind) const {
  ParticleGroupView v;
  v.kind = kind;
  v.count = count;
  v.ids = ids.data();
  for (const auto& d : fields) {
    FieldView f;
    f.info = d.info;
    f.components = d.components;
    f.stride = static_cast<std::size_t>(d.components);
    for (int c = 0; c < d.components && c < 3; ++c) f.data[c] = d.values.data() + c;
    v.fields.push_back(f);
  }
  return v;
}

std::string Snapshot::parameter(const std::string& key, const std::string& fallback) const {
  auto it = parameters.find(key);
  return it == parameters.end() ? fallback : it->second;
}

Snapshot read_snapshot(const std::filesystem::path& path) {
  h5::File f = h5::File::open_read(path);
  h5::Group root(f);
  Snapshot s;
  h5::Group header = root.open_group("Header");
  checked_part_files(header, path);  // a snapshot of several ranks: every part is whole
  s.time = header.attr_double("Time");
  s.step = static_cast<std::uint64_t>(header.attr_int("Step"));
  s.box_size = header.attr_double("BoxSize");
  if (header.has_attr("BoxLo") && header.has_attr("BoxHi") && header.has_attr("Periodic")) {
    const auto lo = header.attr_doubles("BoxLo"), hi = header.attr_doubles("BoxHi");
    const auto per = header.attr_doubles("Periodic");
    if (lo.size() != 3 || hi.size() != 3 || per.size() != 3)
      throw FileError(path.string() + ": /Header BoxLo, BoxHi and Periodic must have 3 entries");
    for (int a = 0; a < 3; ++a)
      s.domain.lo[a] = lo[a], s.domain.hi[a] = hi[a], s.domain.periodic[a] = per[a] != 0;
    s.domain.dim = static_cast<int>(header.attr_int("Dimension"));
  }
  s.units = read_units_group(root);
  h5::Group params = root.open_group("Parameters");
  for (const auto& name : params.attr_names()) {
    if (name == "resolved_scene_toml")
      s.scene_toml = params.attr_string(name);
    else
      s.parameters[name] = params.attr_string(name);
  }
  s.gas = read_group(root, kGasGroup);
  s.points = read_group(root, kPointMassGroup);
  s.dark_matter = read_group(root, kDarkMatterGroup);
  s.stars = read_group(root, kStarGroup);
  if (root.has("Checkpoint")) {
    h5::Group ck = root.open_group("Checkpoint");
    for (const auto& name : ck.children()) s.checkpoint[name] = ck.read_doubles(name);
  }
  return s;
}

std::filesystem::path snapshot_path(const std::filesystem::path& dir, std::size_t index) {
  return dir / fmt::format("snapshot_{:04d}.h5", index);
}

std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& run_dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(run_dir, ec))
    throw FileError("not a run directory: " + run_dir.string());
  static const std::regex pattern(R"(snapshot_(\d{4,})\.h5)");
  for (const auto& e : std::filesystem::directory_iterator(run_dir))
    if (std::regex_match(e.path().filename().string(), pattern)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace orbita::io
