#pragma once
// The run driver: loads a scene, builds its model, steps it to t_end and writes the output
// (snapshots, time series) with a progress line. The top-level loop reads like the algorithm.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/comm.hpp"
#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/core/units.hpp"
#include "orbita/sim/model.hpp"

namespace orbita::sim {

// [run]
struct RunOptions {
  double t_end = 0;             // required
  std::int64_t max_steps = 0;   // 0 = no limit
  double max_energy_error = 0;  // stop when |dE/E0| exceeds it; 0 = off
};

// [output]
struct OutputOptions {
  std::filesystem::path dir;          // default runs/<scene name>
  std::string dir_where;              // "file:line" of [output] dir, empty when defaulted
  double snapshot_every = 0;          // default t_end / 50
  std::int64_t timeseries_every = 1;  // steps between rows
  bool checkpoint = true;             // the integrator state in every snapshot
  double checkpoint_every_wall = 0;   // seconds of wall time between checkpoint files; 0 = off
};

// A scene loaded and validated: nothing runs until run() is called.
struct Scene {
  std::filesystem::path file;
  std::string name;  // file stem
  Config config;
  UnitSystem units;
  RunOptions run;
  OutputOptions output;
  std::unique_ptr<Model> model;
  std::vector<std::string>
      notes;  // what loading assumed (a file setup's units, ...): logged by run
  // The ranks it runs on (one unless `orbita run` was started by mpirun): rank 0 writes.
  std::shared_ptr<const par::Comm> comm = par::serial_comm();
};

// Reads the scene, applies the overrides ("key=value"), builds the model and checks that no key
// is unknown. Throws InputError (ConfigError, FileError) for bad input.
// On several ranks (`comm`) every rank loads the scene and builds the same set-up, then keeps its
// part (gas_system.hpp).
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                 std::shared_ptr<const par::Comm> comm = nullptr);

struct RunControl {
  std::filesystem::path out_override;  // --out
  bool resume = false;                 // --resume: continue from the last snapshot's checkpoint
  std::FILE* log = stderr;
  // Set (e.g. by a SIGINT handler in main) to stop cleanly: the driver writes a snapshot with a
  // checkpoint, flushes the time series and throws Interrupted.
  const std::atomic<bool>* stop = nullptr;
};

// The run was stopped on request after saving its state; `orbita run --resume` continues it.
// what() says where it stopped and which file holds the state.
class Interrupted : public RunError {
 public:
  using RunError::RunError;
};

struct RunSummary {
  std::uint64_t steps = 0;
  double time = 0;
  std::size_t snapshots = 0;
  std::filesystem::path out_dir;
  double wall_seconds = 0;
  double energy_error = 0;  // max |dE/E0| over the rows written
  // Cost: particle updates of this process's steps and their wall time (outputs included), the
  // particles at the end (gas, collisionless and point masses) and the peak resident memory.
  std::uint64_t particle_steps = 0;
  double step_seconds = 0;
  std::size_t particles = 0;
  double peak_resident_bytes = 0;
};

RunSummary run(Scene& scene, const RunControl& control);

}  // namespace orbita::sim
