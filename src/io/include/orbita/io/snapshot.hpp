#pragma once
// Snapshots: one HDF5 file per output, laid out as GADGET/SWIFT snapshots (see README, "Output
// format"). /PartType0 holds gas, /PartType1 dark matter, /PartType4 collisionless stars,
// /PartType5 the point masses (stars, planets, sinks). The collisionless groups are written only
// when a run has such particles (NumPart_* is 0 for them otherwise).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "orbita/core/domain.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/core/units.hpp"
#include "orbita/io/checkpoint.hpp"

namespace orbita::io {

inline constexpr const char* kGasGroup = "PartType0";
inline constexpr const char* kDarkMatterGroup = "PartType1";
inline constexpr const char* kStarGroup = "PartType4";
inline constexpr const char* kPointMassGroup = "PartType5";

// What the simulator hands to the writer.
struct SnapshotContent {
  double time = 0;
  std::uint64_t step = 0;
  std::size_t index = 0;  // NNNN in snapshot_NNNN.h5
  UnitSystem units;
  std::vector<std::pair<std::string, std::string>> parameters;  // resolved scene, flat
  std::string scene_toml;                                       // resolved scene, as TOML
  ParticleGroupView gas;                                        // kind "gas" (may be empty)
  ParticleGroupView points;                                     // kind "point_masses"
  std::vector<std::string> point_names;                         // names of the point masses
  ParticleGroupView dark_matter;                                // kind "dark_matter" (may be empty)
  ParticleGroupView stars;                                      // kind "stars" (may be empty)
  double box_size = 0;                                          // 0 = open boundaries
  Domain domain;                                                // bounds, periodicity, dim
  CheckpointView checkpoint;  // integrator state, /Checkpoint (views: kept alive by the caller)
};

// Writes `path` atomically (temporary name, then rename).
void write_snapshot(const std::filesystem::path& path, const SnapshotContent& s);

// A dataset read back: row-major count x components.
struct Dataset {
  FieldInfo info;
  int components = 1;
  std::vector<double> values;
  double cgs_conversion = 1.0;
  std::string units;
};

struct ParticleGroup {
  std::size_t count = 0;
  std::vector<std::uint64_t> ids;
  std::vector<Dataset> fields;
  std::vector<std::string> names;  // point masses only

  const Dataset* find(const std::string& name) const;
  // A view over the stored arrays (valid while this object lives).
  ParticleGroupView view(const std::string& kind) const;
};

struct Snapshot {
  double time = 0;
  std::uint64_t step = 0;
  UnitSystem units;
  std::map<std::string, std::string> parameters;  // "sph.kernel" -> "\"cubic\""
  std::string scene_toml;
  double box_size = 0;
  // From /Header BoxLo, BoxHi, Periodic, Dimension (snapshots without them: dim 3, open).
  Domain domain;
  ParticleGroup gas, points;
  ParticleGroup dark_matter, stars;  // empty (count 0) when the file has none
  std::map<std::string, std::vector<double>> checkpoint;

  // A resolved scene value as text (TOML literal), or `fallback` when absent.
  std::string parameter(const std::string& key, const std::string& fallback = {}) const;
};

// Reads a snapshot written by write_snapshot. Throws FileError naming the file on any problem.
Snapshot read_snapshot(const std::filesystem::path& path);

// snapshot_NNNN.h5 files of a run directory, in index order.
std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& run_dir);
std::filesystem::path snapshot_path(const std::filesystem::path& dir, std::size_t index);

}  // namespace orbita::io
