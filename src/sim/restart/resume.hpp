#pragma once
// --resume: the newest checkpoint of a run directory that reads back whole (snapshots and
// checkpoint files alike, newest by step), each one passed over named on the log with its reason.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "orbita/sim/model.hpp"
#include "output/run_output.hpp"

namespace orbita::sim {

struct ResumePoint {
  CheckpointRef from;
  std::size_t next_index = 0;  // the next snapshot_NNNN.h5 to write
  std::optional<double> e0;    // the run's initial total energy, when the checkpoint has it
};

// Restores `model` from the newest usable checkpoint in `dir`; throws InputError when none is.
ResumePoint resume_from(Model& model, const std::filesystem::path& dir, std::FILE* log);

}  // namespace orbita::sim
