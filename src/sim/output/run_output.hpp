#pragma once
// What a run writes, and what it says when it cannot: snapshots on the simulated-time schedule,
// checkpoint files on the wall-clock one, time-series rows, and failed_state.h5 when the state
// goes bad. Every write error becomes a RunError naming the file and the last good checkpoint
// (the files written before stay whole: each is renamed into place only when complete).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orbita/io/checkpoint.hpp"
#include "orbita/io/parts.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::sim {

// Fails with InputError (exit 2) naming --out or [output] dir (with its file:line) when `dir`
// cannot be created or written; with `resume`, `dir` must already be a directory.
void check_output_dir(const std::filesystem::path& dir, const OutputOptions& o,
                      const RunControl& control);

// The last file holding a checkpoint the run can continue from.
struct CheckpointRef {
  std::filesystem::path file;
  double time = 0;
  std::uint64_t step = 0;
  std::string describe() const;  // "DIR/snapshot_0004.h5 (t = 5.2, step 120)"
};

class RunOutput {
 public:
  // Opens (resume) or creates the time series. On resume a damaged or missing timeseries.h5 is
  // set aside as timeseries.damaged.h5 and a fresh one starts at the checkpoint time
  // (fresh_series() is then true, and the caller writes its first row).
  RunOutput(Scene& s, std::filesystem::path dir, bool resume, std::FILE* log);

  void set_resumed(const CheckpointRef& from, std::size_t next_index, std::optional<double> e0);
  bool fresh_series() const { return fresh_series_; }

  void snapshot(std::uint64_t step);
  void checkpoint_file(std::uint64_t step);  // checkpoint_NNNNNNNN.h5; keeps the last two
  void row(std::uint64_t step);              // a time-series row (and the energy bound)
  void check_energy(std::uint64_t step);     // the energy bound alone, when no row is due
  // Writes failed_state.h5 and throws RunError: `what` at the model's time and `step`.
  [[noreturn]] void fail(std::uint64_t step, const std::string& what);

  std::size_t written() const { return next_index_; }
  double max_energy_error() const { return max_de_; }
  const std::optional<CheckpointRef>& last_checkpoint() const { return last_checkpoint_; }
  void flush();

 private:
  StateSnapshot checkpoint_state(std::uint64_t step) const;
  // On several ranks (rank_parts.cpp): every rank writes its part, then rank 0 the joined file.
  void snapshot_parts(std::uint64_t step, const RankShare& share);
  void checkpoint_parts(std::uint64_t step, const RankShare& share);
  void add_run_entries(State& shared, std::uint64_t step) const;
  StateSnapshot joined_entries(const RankShare& share, std::uint64_t step,
                               const std::vector<io::OutputPart>& parts) const;
  void energy(std::uint64_t step, double total);
  std::string last_checkpoint_text() const;
  [[noreturn]] void write_failed(const std::filesystem::path& file, const std::exception& e);

  Scene& scene_;
  std::filesystem::path dir_;
  std::FILE* log_;
  bool writes_;  // rank 0: the time series and the whole or joined files
  std::vector<std::uint64_t> initial_ids_;
  std::unique_ptr<io::TimeseriesWriter> series_;
  bool fresh_series_ = false;
  std::size_t next_index_ = 0;
  std::optional<CheckpointRef> last_checkpoint_;
  bool have_e0_ = false;
  double e0_ = 0, max_de_ = 0;
};

}  // namespace orbita::sim
