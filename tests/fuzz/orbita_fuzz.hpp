#pragma once
// The two corpora of fuzz_cli and their options.
#include <cstdint>
#include <filesystem>
#include <string>

#include "runner.hpp"

namespace orbita_fuzz {

struct Options {
  std::string corpus;                                     // "scenes" or "snapshots"
  std::filesystem::path source = ORBITA_FUZZ_SOURCE_DIR;  // the repository (scenes/)
  std::filesystem::path work;  // temporary cases; removed when every case passed
  std::uint64_t seed = 14;
  int per_scene = 75;      // mutants of each shipped scene
  int per_snapshot = 100;  // damaged copies of each base run's newest snapshot
  // Render (alone and among good snapshots) every n-th damaged snapshot and those with zero
  // particles: a render costs 0.3-0.8 s (VTK/OSMesa), ten times an `info` or a `--resume`.
  int render_every = 4;
  Limits limits;
  bool keep = false;
};

// True when the code under test carries AddressSanitizer (RLIMIT_AS cannot be used with it).
bool sanitized_build();

void run_scene_corpus(const Options& o, Runner& runner);
void run_snapshot_corpus(const Options& o, Runner& runner);

}  // namespace orbita_fuzz
