// Choosing the checkpoint to continue from: the newest checkpoint file and the newest snapshot
// that read back whole (checksum verified), whichever has the later step.
#include "restart/resume.hpp"

#include <fmt/format.h>

#include "orbita/core/errors.hpp"
#include "orbita/io/checkpoint.hpp"
#include "orbita/io/snapshot.hpp"

namespace orbita::sim {

namespace {

struct Found {
  std::filesystem::path file;
  io::Checkpoint checkpoint;
};

void skipped(std::FILE* log, const std::filesystem::path& f, const std::exception& e) {
  fmt::print(log, "orbita: --resume: skipped {}: {}\n", f.filename().string(), e.what());
}

std::optional<Found> newest_checkpoint_file(const std::filesystem::path& dir, std::FILE* log) {
  const auto files = io::list_checkpoint_files(dir);
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    try {
      return Found{*it, io::read_checkpoint(*it)};
    } catch (const std::exception& e) {
      skipped(log, *it, e);
    }
  }
  return std::nullopt;
}

// The newest snapshot with a usable checkpoint after step `after` (if any), and the index of the
// newest snapshot at or before the chosen state (the next one written follows it).
std::optional<Found> newest_snapshot(const std::vector<std::filesystem::path>& snaps,
                                     std::optional<std::uint64_t> after, std::FILE* log,
                                     std::size_t& next_index) {
  next_index = 0;
  for (std::size_t k = snaps.size(); k-- > 0;) {
    try {
      if (after && io::read_step(snaps[k]) <= *after) {
        next_index = k + 1;
        return std::nullopt;
      }
      Found f{snaps[k], io::read_checkpoint(snaps[k])};
      next_index = k + 1;
      return f;
    } catch (const std::exception& e) {
      skipped(log, snaps[k], e);
    }
  }
  return std::nullopt;
}

}  // namespace

ResumePoint resume_from(Model& model, const std::filesystem::path& dir, std::FILE* log) {
  std::optional<Found> chosen = newest_checkpoint_file(dir, log);
  std::optional<std::uint64_t> after;
  if (chosen) after = chosen->checkpoint.step;
  ResumePoint p;
  if (auto snap = newest_snapshot(io::list_snapshots(dir), after, log, p.next_index))
    chosen = std::move(snap);
  if (!chosen)
    throw InputError("--resume: no snapshot or checkpoint file with a usable checkpoint in " +
                     dir.string());
  io::CheckpointState& state = chosen->checkpoint.state;
  const auto step_it = state.find("orbita_step");
  if (step_it == state.end() || step_it->second.size() != 1)
    throw InputError("--resume: " + chosen->file.string() + ": /Checkpoint has no orbita_step");
  const auto step = static_cast<std::uint64_t>(step_it->second[0]);
  state.erase(step_it);
  if (auto e0 = state.find("orbita_e0"); e0 != state.end()) {
    if (e0->second.size() == 1) p.e0 = e0->second[0];
    state.erase(e0);
  }
  model.restore(state);
  p.from = CheckpointRef{chosen->file, model.time(), step};
  fmt::print(log, "orbita: --resume: continuing from {}{}\n", p.from.describe(),
             chosen->checkpoint.verified
                 ? ""
                 : " (its checkpoint has no checksum: written by an older orbita, not verified)");
  return p;
}

}  // namespace orbita::sim
