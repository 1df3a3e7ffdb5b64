#pragma once
// The /Checkpoint group with its checksum, shared by snapshots and checkpoint files.
#include "h5/h5.hpp"
#include "orbita/io/checkpoint.hpp"

namespace orbita::io {

void write_checkpoint_group(const h5::Group& root, const CheckpointView& state);

}  // namespace orbita::io
