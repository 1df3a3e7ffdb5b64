#pragma once
// Checkpoints: the integrator state a run needs to continue bit-identically, stored as the
// /Checkpoint group of a snapshot or of a checkpoint file (checkpoint_NNNNNNNN.h5, written on a
// wall-clock interval). Every /Checkpoint carries a checksum of its datasets (attribute
// `checksum`, "fnv1a64:<16 hex digits>") so a restart can tell a whole state from a damaged one.
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "orbita/io/checkpoint_array.hpp"

namespace orbita::io {

using CheckpointState = std::map<std::string, std::vector<double>>;
// What is written: every dataset by name, as a view of a model's own arrays or as values made
// block by block (checkpoint_array.hpp), so that writing a checkpoint copies no particle data.
using CheckpointView = std::map<std::string, CheckpointArray>;
CheckpointView view_of(const CheckpointState& state);

// FNV-1a (64 bit) over every dataset in name order: its name, its length and its values' bytes.
std::string checkpoint_checksum(const CheckpointView& state);
std::string checkpoint_checksum(const CheckpointState& state);

// A checkpoint read back and verified.
struct Checkpoint {
  double time = 0;
  std::uint64_t step = 0;
  CheckpointState state;
  bool verified = false;  // false: written without a checksum (by an older orbita)
};

// Reads /Header Time and Step and /Checkpoint of a snapshot or checkpoint file and checks the
// checksum. Throws FileError saying why the file holds no usable checkpoint (unreadable, no
// /Checkpoint group, checksum mismatch).
Checkpoint read_checkpoint(const std::filesystem::path& path);

// /Header Step of a snapshot or checkpoint file (reads nothing else); throws FileError.
std::uint64_t read_step(const std::filesystem::path& path);

// Writes a checkpoint file (a /Header with Time and Step, and /Checkpoint) atomically.
void write_checkpoint_file(const std::filesystem::path& path, double time, std::uint64_t step,
                           const CheckpointView& state);
void write_checkpoint_file(const std::filesystem::path& path, double time, std::uint64_t step,
                           const CheckpointState& state);

// checkpoint_NNNNNNNN.h5 (NNNNNNNN: the step) and the checkpoint files of a run directory, in
// step order.
std::filesystem::path checkpoint_file_path(const std::filesystem::path& dir, std::uint64_t step);
std::vector<std::filesystem::path> list_checkpoint_files(const std::filesystem::path& dir);

}  // namespace orbita::io
