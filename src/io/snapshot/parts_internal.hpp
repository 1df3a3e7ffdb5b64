#pragma once
// What the writers and readers of outputs of several part files share (parts.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "checkpoint/checkpoint_group.hpp"
#include "h5/h5.hpp"
#include "orbita/io/parts.hpp"

namespace orbita::io {

// The part files of a joined output: names relative to its directory, and what each holds.
struct JoinedParts {
  std::vector<std::string> files;
  std::vector<OutputPart> parts;
};

// Which file of a snapshot this is: a whole one (count 1, joined null), a part of `count`, or
// the joined file (count 1, joined set). gas_total: the gas of the whole snapshot.
struct SnapshotFiles {
  int count = 1;
  std::uint64_t gas_total = 0;
  const JoinedParts* joined = nullptr;
};

void write_snapshot_file(const std::filesystem::path& path, const SnapshotContent& s,
                         const SnapshotFiles& files);

// A checkpoint file: whole (joined null), or the joined file of `joined`'s parts.
void write_checkpoint_file_with(const std::filesystem::path& path, double time, std::uint64_t step,
                                const CheckpointView& state, const JoinedParts* joined);

// /Header PartFiles: the part names, one per line.
std::string part_list(const JoinedParts& j);
// The per-particle checkpoint entries of the joined file, from the parts' /Checkpoint.
PartEntries checkpoint_sources(const JoinedParts& j);

// The parts a joined file names in /Header PartFiles (none for any other file), resolved
// against its directory; each is checked whole (its seal) here.
std::vector<std::filesystem::path> checked_part_files(const h5::Group& header,
                                                      const std::filesystem::path& joined);

}  // namespace orbita::io
