#pragma once
// The /Checkpoint group with its checksum, shared by snapshots and checkpoint files.
#include <map>
#include <string>
#include <vector>

#include "h5/h5.hpp"
#include "orbita/io/checkpoint.hpp"

namespace orbita::io {

// The per-particle entries of a joined checkpoint (parts.hpp): name -> the parts' datasets.
using PartEntries = std::map<std::string, std::vector<h5::Group::VirtualSource>>;

// `state` with its checksum; `parts` are added as virtual datasets, which the checksum leaves to
// each part's own.
void write_checkpoint_group(const h5::Group& root, const CheckpointView& state,
                            const PartEntries& parts = {});

}  // namespace orbita::io
