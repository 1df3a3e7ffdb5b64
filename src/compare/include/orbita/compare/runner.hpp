#pragma once
// Runs the variants as `orbita run` child processes (fork + exec of the orbita executable: the
// OpenMP runtime of the parent, which loaded the scenes, does not survive a fork without exec),
// several at once, each with its share of the cores, output and log in DIR/<variant>/.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace orbita::compare {

struct RunRequest {
  std::string name;                    // run directory DIR/<name>
  std::vector<std::string> overrides;  // --set list
};

struct RunOutcome {
  bool ok = false;
  bool stopped = false;  // stopped by the time limit (SIGTERM: the run saved its state)
  int exit_code = -1;
  std::string message;      // the run's last log line when it failed
  double wall_seconds = 0;  // of the child process (scene setup included)
};

// How many runs at once, the threads of each, and the wall-time limit of each run.
struct Parallelism {
  int at_once = 1, threads_each = 1;
  double timeout = 0;  // seconds; 0 = none
  // > 0: once the first request (the reference row) has ended well, every other run's limit
  // becomes min(timeout, max(relative_floor, relative_timeout x the reference's wall time)), so
  // a variant whose step collapses (Euler on the toy star) is stopped after a fair share of time.
  double relative_timeout = 0;
  double relative_floor = 30;  // seconds
};

// `threads` > 0 (--threads): each run gets that many, and max(1, cores / threads) run at once;
// else min(runs, cores) at once, each with max(1, cores / at_once) threads.
Parallelism plan(int runs, int threads, int cores);

// Runs every request with `exe run SCENE --out DIR/<name> --threads T --set ...`, stdout and
// stderr in DIR/<name>/run.log, and writes DIR/<name>/compare_run.toml (status, exit code, wall
// time, message, overrides). A run still going after its limit (p.timeout, or the relative one
// once the reference has ended) gets SIGTERM: `orbita run`
// then writes a snapshot with its state and ends (ok, stopped: its numbers cover the time it
// reached); SIGKILL 30 s later if it has not. A failed run is an outcome, not an exception;
// FileError when a directory cannot be made or a process cannot be started.
std::vector<RunOutcome> run_all(const std::filesystem::path& exe,
                                const std::filesystem::path& scene,
                                const std::vector<RunRequest>& requests,
                                const std::filesystem::path& out_dir, Parallelism p,
                                std::FILE* log);

}  // namespace orbita::compare
