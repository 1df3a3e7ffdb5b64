#pragma once
// Outputs written by several MPI ranks: each rank writes its own particles to a part file, as
// GADGET's multi-file snapshots do (snapdir_NNNN/snapshot_NNNN.K.h5, NumFilesPerSnapshot = the
// ranks), and rank 0 then writes snapshot_NNNN.h5 with exactly the one-rank layout, whose
// particle datasets are HDF5 virtual datasets joining the parts in rank order (the shared rest,
// header, units, parameters, point masses, is stored in it). h5py, yt and `orbita render` read
// it as any snapshot; no rank ever holds another rank's particles. The same holds for checkpoint
// files (ckptdir_NNNNNNNN/checkpoint_NNNNNNNN.K.h5 joined by checkpoint_NNNNNNNN.h5): the
// per-particle checkpoint arrays are in the parts, with each part's own checksum.
//
// Readers (read_snapshot, read_checkpoint) check every part listed in /Header PartFiles (its
// seal, and a part checkpoint's checksum) before reading the joined file, and refuse a joined
// file with a missing part instead of reading zeros.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "orbita/io/checkpoint.hpp"
#include "orbita/io/snapshot.hpp"

namespace orbita::io {

// What one rank wrote to its part file.
struct OutputPart {
  std::uint64_t gas = 0;                         // gas particles
  std::map<std::string, std::uint64_t> lengths;  // its checkpoint entries: values in each
};

// dir/snapdir_NNNN/snapshot_NNNN.K.h5 and dir/ckptdir_NNNNNNNN/checkpoint_NNNNNNNN.K.h5.
std::filesystem::path snapshot_part_path(const std::filesystem::path& dir, std::size_t index,
                                         int file);
std::filesystem::path checkpoint_part_path(const std::filesystem::path& dir, std::uint64_t step,
                                           int file);
// The directory of the parts of a joined file (snapdir_NNNN or ckptdir_NNNNNNNN beside it).
std::filesystem::path parts_dir_of(const std::filesystem::path& joined);

// A part: `part` holds this rank's gas and its per-particle checkpoint entries only (no point
// masses); its header counts the whole snapshot's `gas_total` over `files` files.
void write_snapshot_part(const std::filesystem::path& path, SnapshotContent part,
                         std::uint64_t gas_total, int files);

// The joined snapshot: `shared` gives the header, units, parameters, point masses and the
// checkpoint entries common to all ranks; its gas view only names the fields (each part holds
// them). `parts[k]` is what part file k holds.
void write_snapshot_of_parts(const std::filesystem::path& path, const SnapshotContent& shared,
                             const std::vector<OutputPart>& parts);

// A rank's part of a checkpoint file: its per-particle entries (the directory is made).
void write_checkpoint_part(const std::filesystem::path& path, double time, std::uint64_t step,
                           const CheckpointView& part);

void write_checkpoint_file_of_parts(const std::filesystem::path& path, double time,
                                    std::uint64_t step, const CheckpointView& shared,
                                    const std::vector<OutputPart>& parts);

}  // namespace orbita::io
