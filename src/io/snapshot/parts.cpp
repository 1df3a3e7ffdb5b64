// Outputs of several part files joined by virtual datasets (parts.hpp).
#include <fmt/format.h>

#include <functional>
#include <sstream>

#include "orbita/core/collisionless.hpp"
#include "orbita/core/errors.hpp"
#include "snapshot/parts_internal.hpp"

namespace orbita::io {

namespace {

// The joined file's view of its parts: names relative to its own directory.
JoinedParts joined(const std::filesystem::path& path, const std::vector<OutputPart>& parts,
                   const std::function<std::filesystem::path(int)>& part_path) {
  JoinedParts j;
  j.parts = parts;
  for (std::size_t k = 0; k < parts.size(); ++k)
    j.files.push_back(
        std::filesystem::relative(part_path(static_cast<int>(k)), path.parent_path()).string());
  return j;
}

}  // namespace

std::filesystem::path snapshot_part_path(const std::filesystem::path& dir, std::size_t index,
                                         int file) {
  return dir / fmt::format("snapdir_{:04d}", index) /
         fmt::format("snapshot_{:04d}.{}.h5", index, file);
}

std::filesystem::path checkpoint_part_path(const std::filesystem::path& dir, std::uint64_t step,
                                           int file) {
  return dir / fmt::format("ckptdir_{:08d}", step) /
         fmt::format("checkpoint_{:08d}.{}.h5", step, file);
}

std::filesystem::path parts_dir_of(const std::filesystem::path& joined) {
  const std::string stem = joined.stem().string();  // snapshot_NNNN, checkpoint_NNNNNNNN
  const std::size_t cut = stem.find('_');
  const std::string kind = stem.substr(0, cut) == "checkpoint" ? "ckptdir" : "snapdir";
  return joined.parent_path() / (kind + stem.substr(cut == std::string::npos ? stem.size() : cut));
}

namespace {

void make_parts_dir(const std::filesystem::path& part) {
  std::error_code ec;
  std::filesystem::create_directories(part.parent_path(), ec);
  if (ec) throw FileError("cannot create " + part.parent_path().string() + ": " + ec.message());
}

}  // namespace

void write_snapshot_part(const std::filesystem::path& path, SnapshotContent part,
                         std::uint64_t gas_total, int files) {
  make_parts_dir(path);
  part.points = PointMasses{}.view();  // the joined file holds them, and the collisionless ones
  part.point_names.clear();
  part.dark_matter = CollisionlessParticles{}.view(CollisionlessType::dark_matter);
  part.stars = CollisionlessParticles{}.view(CollisionlessType::stars);
  write_snapshot_file(path, part, SnapshotFiles{files, gas_total, nullptr});
}

void write_snapshot_of_parts(const std::filesystem::path& path, const SnapshotContent& shared,
                             const std::vector<OutputPart>& parts) {
  const JoinedParts j = joined(
      path, parts, [&](int k) { return snapshot_part_path(path.parent_path(), shared.index, k); });
  std::uint64_t total = 0;
  for (const auto& p : parts) total += p.gas;
  write_snapshot_file(path, shared, SnapshotFiles{1, total, &j});
}

void write_checkpoint_part(const std::filesystem::path& path, double time, std::uint64_t step,
                           const CheckpointView& part) {
  make_parts_dir(path);
  write_checkpoint_file(path, time, step, part);
}

void write_checkpoint_file_of_parts(const std::filesystem::path& path, double time,
                                    std::uint64_t step, const CheckpointView& shared,
                                    const std::vector<OutputPart>& parts) {
  const JoinedParts j =
      joined(path, parts, [&](int k) { return checkpoint_part_path(path.parent_path(), step, k); });
  write_checkpoint_file_with(path, time, step, shared, &j);
}

std::string part_list(const JoinedParts& j) {
  std::string s;
  for (const auto& f : j.files) s += f + "\n";
  return s;
}

PartEntries checkpoint_sources(const JoinedParts& j) {
  PartEntries e;
  for (std::size_t k = 0; k < j.parts.size(); ++k)
    for (const auto& [name, n] : j.parts[k].lengths)
      e[name].push_back({j.files[k], "Checkpoint/" + name, n});
  return e;
}

std::vector<std::filesystem::path> checked_part_files(const h5::Group& header,
                                                      const std::filesystem::path& joined) {
  std::vector<std::filesystem::path> out;
  if (!header.has_attr("PartFiles")) return out;
  std::istringstream lines(header.attr_string("PartFiles"));
  for (std::string name; std::getline(lines, name);) {
    if (name.empty()) continue;
    const auto p = joined.parent_path() / name;
    if (!std::filesystem::exists(p))
      throw FileError(fmt::format("{}: its part file {} is missing", joined.string(), p.string()));
    h5::verify_seal(p);
    out.push_back(p);
  }
  return out;
}

}  // namespace orbita::io
