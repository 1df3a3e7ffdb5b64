// The run's files: snapshots, checkpoint files, time-series rows, and the failure report.
#include "output/run_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "orbita/core/errors.hpp"
#include "orbita/io/parts.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/sim/diagnostics.hpp"
#include "output/output_content.hpp"

namespace orbita::sim {

namespace {

std::string name_of_dir(const std::filesystem::path& dir, const OutputOptions& o,
                        const RunControl& control) {
  if (!control.out_override.empty()) return "--out " + dir.string();
  if (!o.dir_where.empty())
    return fmt::format("[output] dir = \"{}\" ({})", dir.string(), o.dir_where);
  return fmt::format("[output] dir = \"{}\" (the default)", dir.string());
}

}  // namespace

void check_output_dir(const std::filesystem::path& dir, const OutputOptions& o,
                      const RunControl& control) {
  std::error_code ec;
  if (control.resume) {
    if (!std::filesystem::is_directory(dir, ec))
      throw InputError(name_of_dir(dir, o, control) + ": --resume: no run directory there");
  } else if (std::filesystem::create_directories(dir, ec); ec) {
    throw InputError(fmt::format("{}: cannot create the output directory: {}",
                                 name_of_dir(dir, o, control), ec.message()));
  }
  // A file created and removed again: the only test that holds for root and for ACLs alike.
  const auto probe = dir / fmt::format(".orbita_write_test.{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
    throw InputError(fmt::format("{}: the output directory is not writable: {}",
                                 name_of_dir(dir, o, control), std::strerror(errno)));
  ::close(fd);
  std::filesystem::remove(probe, ec);
}

std::string CheckpointRef::describe() const {
  return fmt::format("{} (t = {:.9g}, step {})", file.string(), time, step);
}

RunOutput::RunOutput(Scene& s, std::filesystem::path dir, bool resume, std::FILE* log)
    : scene_(s),
      dir_(std::move(dir)),
      log_(log),
      writes_(s.comm->root()),
      initial_ids_(s.model->bodies().id) {
  if (!writes_) return;  // rank 0 writes the time series
  const auto path = dir_ / "timeseries.h5";
  const auto bodies = s.model->bodies();
  const double t = s.model->time();
  auto open = [&](bool append) {
    series_ = std::make_unique<io::TimeseriesWriter>(path, s.units, bodies.name,
                                                     s.config.resolved_toml(), append, t);
  };
  if (!resume) {
    try {
      open(false);
    } catch (const std::exception& e) {
      write_failed(path, e);
    }
    return;
  }
  std::string damage;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    damage = "is missing";
  } else {
    try {
      open(true);
      return;
    } catch (const std::exception& e) {
      damage = std::string("is damaged (") + e.what() + ")";
    }
  }
  series_.reset();
  const auto aside = dir_ / "timeseries.damaged.h5";
  if (std::filesystem::exists(path, ec)) std::filesystem::rename(path, aside, ec);
  fmt::print(log_, "orbita: --resume: {} {}; {}a new one starts at t = {:.9g}\n", path.string(),
             damage, damage == "is missing" || ec ? "" : "kept as " + aside.string() + ", ", t);
  try {
    open(false);
  } catch (const std::exception& e) {
    write_failed(path, e);
  }
  fresh_series_ = true;
}

void RunOutput::set_resumed(const CheckpointRef& from, std::size_t next_index,
                            std::optional<double> e0) {
  last_checkpoint_ = from;
  next_index_ = next_index;
  if (e0) {
    e0_ = *e0;
    have_e0_ = true;
  }
}

StateSnapshot RunOutput::checkpoint_state(std::uint64_t step) const {
  StateSnapshot c = scene_.model->save_snapshot();
  add_run_entries(c.owned, step);
  return c;
}

void RunOutput::add_run_entries(State& shared, std::uint64_t step) const {
  shared["orbita_step"] = {static_cast<double>(step)};
  if (have_e0_) shared["orbita_e0"] = {e0_};
}

void RunOutput::snapshot(std::uint64_t step) {
  if (auto share = scene_.model->rank_share()) return snapshot_parts(step, *share);
  const OutputParticles particles(*scene_.model);
  io::SnapshotContent c = content_of(scene_, step, next_index_, particles);
  StateSnapshot state;  // the checkpoint's views borrow the model's arrays, as c's do
  if (scene_.output.checkpoint) {
    state = checkpoint_state(step);
    c.checkpoint = state.view();
  }
  const auto path = io::snapshot_path(dir_, next_index_);
  flush();  // first: the time series always reaches the newest checkpoint
  try {
    if (writes_) io::write_snapshot(path, c);
  } catch (const std::exception& e) {
    write_failed(path, e);
  }
  ++next_index_;
  if (scene_.output.checkpoint) last_checkpoint_ = CheckpointRef{path, c.time, step};
}

void RunOutput::checkpoint_file(std::uint64_t step) {
  const auto path = io::checkpoint_file_path(dir_, step);
  const double t = scene_.model->time();
  flush();
  if (auto share = scene_.model->rank_share()) {
    checkpoint_parts(step, *share);
  } else {
    const StateSnapshot state = checkpoint_state(step);
    try {
      io::write_checkpoint_file(path, t, step, state.view());
    } catch (const std::exception& e) {
      last_checkpoint_.reset();
      write_failed(path, e);
    }
  }
  last_checkpoint_ = CheckpointRef{path, t, step};
  if (!writes_) return;
  // Keep this one and the one before it (the list is in step order); files after it are of an
  // abandoned future (a run resumed from an earlier state).
  const auto files = io::list_checkpoint_files(dir_);
  const auto self = std::find(files.begin(), files.end(), path);
  std::error_code ec;
  for (auto it = files.begin(); it != files.end(); ++it)
    if (it != self && it + 1 != self) {
      std::filesystem::remove(*it, ec);
      std::filesystem::remove_all(io::parts_dir_of(*it), ec);  // its parts, if ranks wrote it
    }
}

void RunOutput::row(std::uint64_t step) {
  const Conserved d = scene_.model->diagnostics();
  if (!std::isfinite(d.total())) fail(step, "non-finite energy (the run has diverged)");
  if (series_) try {
      series_->append(d);
      if (!initial_ids_.empty())
        series_->append(orbits_row(d.time, scene_.model->bodies(), initial_ids_));
    } catch (const std::exception& e) {
      write_failed(dir_ / "timeseries.h5", e);
    }
  energy(step, d.total());
}

void RunOutput::check_energy(std::uint64_t step) {
  if (scene_.run.max_energy_error > 0) energy(step, scene_.model->diagnostics().total());
}

void RunOutput::energy(std::uint64_t step, double total) {
  if (!have_e0_) {
    e0_ = total;
    have_e0_ = true;
    return;
  }
  if (e0_ == 0) return;
  const double de = std::abs((total - e0_) / e0_);
  max_de_ = std::max(max_de_, de);
  const double bound = scene_.run.max_energy_error;
  if (bound > 0 && !(de <= bound))
    fail(step, fmt::format("energy error |dE/E0| = {:.3e} exceeds run.max_energy_error = {:.3e}",
                           de, bound));
}

std::string RunOutput::last_checkpoint_text() const {
  if (last_checkpoint_) return "the last good checkpoint is " + last_checkpoint_->describe();
  if (!scene_.output.checkpoint && scene_.output.checkpoint_every_wall == 0)
    return "no checkpoint on disk (output.checkpoint = false)";
  return "no checkpoint written yet";
}

void RunOutput::fail(std::uint64_t step, const std::string& what) {
  const OutputParticles particles(*scene_.model);
  const auto path = dir_ / "failed_state.h5";
  std::string saved;
  try {
    const io::SnapshotContent c = content_of(scene_, step, next_index_, particles);
    if (writes_) io::write_snapshot(path, c);
    saved = "the failed state is in " + path.string();
  } catch (const std::exception& e) {
    saved = std::string("the failed state could not be written: ") + e.what();
  }
  throw RunError(fmt::format("{} at t = {:.9g}, step {}; {}; {}", what, scene_.model->time(), step,
                             last_checkpoint_text(), saved));
}

void RunOutput::write_failed(const std::filesystem::path& file, const std::exception& e) {
  const std::string what = e.what();
  const std::string prefix = "cannot write " + file.string();
  throw RunError(fmt::format("{}; the snapshots written before it are whole; {}",
                             what.rfind(prefix, 0) == 0 ? what : prefix + ": " + what,
                             last_checkpoint_text()));
}

void RunOutput::flush() {
  if (!series_) return;
  try {
    series_->flush();
  } catch (const std::exception& e) {
    write_failed(dir_ / "timeseries.h5", e);
  }
}

}  // namespace orbita::sim
