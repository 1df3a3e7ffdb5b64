// Snapshots and checkpoint files of a run on several ranks (orbita/io/parts.hpp): every rank
// writes its own particles to its part file, then rank 0 writes the file that joins them, with
// the one-rank layout. No rank gathers another rank's particles.
#include <fmt/format.h>

#include "orbita/io/parts.hpp"
#include "output/output_content.hpp"
#include "output/run_output.hpp"

namespace orbita::sim {

namespace {

// What every rank wrote (on rank 0; empty elsewhere): its gas and the length of each of its
// per-particle checkpoint entries, in name order (the same names on every rank).
std::vector<io::OutputPart> parts_written(const par::Comm& comm, std::size_t gas,
                                          const io::CheckpointView& particles) {
  std::vector<double> mine{static_cast<double>(gas)}, all;
  for (const auto& [name, a] : particles) mine.push_back(static_cast<double>(a.size()));
  std::vector<int> counts;
  comm.gather(mine, all, counts);
  std::vector<io::OutputPart> parts;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const double* row = &all[k * mine.size()];
    io::OutputPart p;
    p.gas = static_cast<std::uint64_t>(row[0]);
    std::size_t c = 1;
    for (const auto& [name, a] : particles) p.lengths[name] = static_cast<std::uint64_t>(row[c++]);
    parts.push_back(std::move(p));
  }
  return parts;
}

// Rank 0 clears what an earlier run left under this name (a run resumed from an earlier
// state overwrites its abandoned future), then every rank may write its part.
void clear_old(const par::Comm& comm, const std::filesystem::path& joined) {
  if (comm.root()) {
    std::error_code ec;
    std::filesystem::remove(joined, ec);
    std::filesystem::remove_all(io::parts_dir_of(joined), ec);
  }
  comm.any(false);  // every rank waits for rank 0
}

}  // namespace

// The checkpoint entries rank 0 writes into the joined file: the shared ones, the run's own,
// and the particles per rank (mpi_counts), which a restart on the same ranks keeps.
StateSnapshot RunOutput::joined_entries(const RankShare& share, std::uint64_t step,
                                        const std::vector<io::OutputPart>& parts) const {
  StateSnapshot shared = share.shared;
  add_run_entries(shared.owned, step);
  std::vector<double> counts;
  for (const auto& p : parts) counts.push_back(static_cast<double>(p.gas));
  shared.owned["mpi_counts"] = std::move(counts);
  return shared;
}

void RunOutput::snapshot_parts(std::uint64_t step, const RankShare& share) {
  const par::Comm& comm = *scene_.comm;
  const OutputParticles particles(*scene_.model, share.gas);
  io::SnapshotContent c = content_of(scene_, step, next_index_, particles);
  const auto path = io::snapshot_path(dir_, next_index_);
  const auto part = io::snapshot_part_path(dir_, next_index_, comm.rank());
  flush();
  clear_old(comm, path);
  const io::CheckpointView mine =
      scene_.output.checkpoint ? share.particles.view() : io::CheckpointView{};
  const std::uint64_t total = comm.sum(share.gas.count);
  try {
    io::SnapshotContent pc = c;
    pc.checkpoint = mine;
    io::write_snapshot_part(part, std::move(pc), total, comm.size());
  } catch (const std::exception& e) {
    write_failed(part, e);
  }
  const std::vector<io::OutputPart> parts = parts_written(comm, share.gas.count, mine);
  if (writes_) {
    const StateSnapshot shared = joined_entries(share, step, parts);
    if (scene_.output.checkpoint) c.checkpoint = shared.view();
    try {
      io::write_snapshot_of_parts(path, c, parts);
    } catch (const std::exception& e) {
      write_failed(path, e);
    }
  }
  comm.any(false);  // the joined file is there before any rank goes on
  ++next_index_;
  if (scene_.output.checkpoint) last_checkpoint_ = CheckpointRef{path, c.time, step};
}

void RunOutput::checkpoint_parts(std::uint64_t step, const RankShare& share) {
  const par::Comm& comm = *scene_.comm;
  const auto path = io::checkpoint_file_path(dir_, step);
  const auto part = io::checkpoint_part_path(dir_, step, comm.rank());
  const double t = scene_.model->time();
  clear_old(comm, path);
  const io::CheckpointView mine = share.particles.view();
  try {
    io::write_checkpoint_part(part, t, step, mine);
  } catch (const std::exception& e) {
    write_failed(part, e);
  }
  const std::vector<io::OutputPart> parts = parts_written(comm, share.gas.count, mine);
  if (writes_) {
    const StateSnapshot shared = joined_entries(share, step, parts);
    try {
      io::write_checkpoint_file_of_parts(path, t, step, shared.view(), parts);
    } catch (const std::exception& e) {
      write_failed(path, e);
    }
  }
  comm.any(false);
}

}  // namespace orbita::sim
