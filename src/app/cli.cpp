// The orbita command line: the only place where exceptions become messages and exit codes:
// 0 success (a run stopped by SIGINT/SIGTERM after saving its state included), 2 bad input
// (scene, option or file), 1 failure during a run.
#include "orbita/app/cli.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "commands.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/parallel/world.hpp"
#include "orbita/sim/run.hpp"
#include "render_command.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitSecondSignal = 130;  // the shell's code for a process ended by SIGINT

// The one piece of process-wide state: set by SIGINT/SIGTERM so a run stops cleanly after the
// current step (a signal handler can only reach a global). Libraries get it as a pointer. A second
// signal while the first is being handled ends the process at once.
std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");
extern "C" void request_stop(int) {
  if (g_stop_requested.exchange(true)) ::_exit(kExitSecondSignal);
}

void install_run_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = request_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write under way when the signal comes must not fail with EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG and the run reports it,
  // instead of the process being killed by SIGXFSZ.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, nullptr);
}

// A word as the shell reads it back: single-quoted unless it is plain.
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=.,/:@%") == std::string::npos)
    return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command that continues an interrupted run: the same scene, overrides and --out.
std::string resume_command(const orbita::app::RunArgs& a) {
  std::string cmd = "orbita run " + shell_word(a.scene.string());
  for (const auto& s : a.sets) cmd += " --set " + shell_word(s);
  cmd += " --resume";
  if (!a.out.empty()) cmd += " --out " + shell_word(a.out.string());
  return cmd;
}

}  // namespace

namespace orbita::app {

int cli_main(int argc, char** argv) {
  CLI::App app{"Orbita: symplectic N-body, SPH with self-gravity, and SPH rendering"};
  app.set_version_flag("--version", std::string("orbita ") + ORBITA_VERSION);
  app.require_subcommand(1);

  RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "Run a scene and write snapshots + time series");
  run_cmd->add_option("scene", run.scene, "Scene file (TOML)")->required();
  run_cmd->add_option("--out", run.out, "Output directory (default: the scene's output.dir)");
  run_cmd->add_option("--set", run.sets, "Override a scene key: --set run.t_end=10")
      ->allow_extra_args(false);
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_flag("--resume", run.resume, "Continue from the last snapshot's checkpoint");

  CheckArgs check;
  auto* check_cmd = app.add_subcommand("check", "Validate a scene and print it resolved");
  check_cmd->add_option("scene", check.scene, "Scene file (TOML)")->required();
  check_cmd->add_option("--set", check.sets, "Override a scene key")->allow_extra_args(false);

  std::filesystem::path info_file;
  auto* info_cmd = app.add_subcommand("info", "Describe a snapshot or timeseries.h5");
  info_cmd->add_option("file", info_file, "HDF5 file written by orbita run")->required();

  std::vector<std::filesystem::path> seal_files;
  auto* seal_cmd = app.add_subcommand(
      "seal", "Accept snapshots edited on purpose (h5py...): re-seal them as they are now");
  seal_cmd->add_option("files", seal_files, "Snapshot, checkpoint or map files")->required();

  CompareArgs compare;
  auto* compare_cmd = app.add_subcommand(
      "compare", "Run a scene with each variation and write one report (report.html, report.md)");
  compare_cmd->add_option("scene", compare.scene, "Scene file (TOML)")->required();
  compare_cmd
      ->add_option("--vary", compare.vary,
                   "One axis of variation: --vary sph.kernel=cubic,wendland_c4; several form the "
                   "product (default: the lecture's comparisons for the scene)")
      ->allow_extra_args(false);
  compare_cmd->add_flag("--zip", compare.zip,
                        "A listed set instead of the product: variant i takes the i-th value of "
                        "every --vary (all with as many values)");
  compare_cmd->add_option(
      "--out", compare.out,
      "Report and run directories (default: the scene's output.dir + _compare)");
  compare_cmd->add_option("--set", compare.sets, "Override a scene key in every variant")
      ->allow_extra_args(false);
  compare_cmd
      ->add_option("--threads", compare.threads,
                   "OpenMP threads of each run (default: the cores shared by the runs at once)")
      ->check(CLI::PositiveNumber);
  compare_cmd
      ->add_option("--timeout", compare.timeout,
                   "Seconds of wall time per run before it is stopped (its state saved, its row "
                   "marked); 0 = no limit (default 600)")
      ->check(CLI::NonNegativeNumber);
  compare_cmd
      ->add_option("--relative-timeout", compare.relative_timeout,
                   "Once the first row has run, stop the others after this many times its wall "
                   "time, at least 30 s (default 20); 0 = only --timeout")
      ->check(CLI::NonNegativeNumber);

  RenderArgs render;
  auto* render_cmd = app.add_subcommand("render", "Render a run: PNGs, ParaView files, movies");
  add_render_options(*render_cmd, render);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  // `orbita run` under mpirun: the MPI world (initialised here, finalised when it goes). A rank
  // that fails ends every rank (others would wait for it in their next collective).
  std::shared_ptr<const orbita::par::Comm> comm;
  auto failed = [&comm](int code) {
    if (comm && comm->size() > 1) {
      std::fflush(stderr);
      comm->abort(code);
    }
    return code;
  };
  try {
    if (*run_cmd) {
      install_run_signal_handlers();
      run.stop = &g_stop_requested;
      comm = orbita::par::world_comm();
      return run_command(run, comm);
    }
    if (*check_cmd) return check_command(check);
    if (*info_cmd) return info_command(info_file);
    if (*seal_cmd) return seal_command(seal_files);
    if (*render_cmd) return render_command(render);
    if (*compare_cmd) {
      for (int i = 0; i < argc; ++i) compare.command += (i ? " " : "") + shell_word(argv[i]);
      return compare_command(compare);
    }
  } catch (const orbita::sim::Interrupted& e) {
    fmt::print(stderr, "\norbita: {}\norbita: continue with: {}\n", e.what(), resume_command(run));
    return kExitOk;
  } catch (const orbita::InputError& e) {
    fmt::print(stderr, "orbita: error: {}\n", e.what());
    return failed(kExitBadInput);
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "orbita: run failed: out of memory\n");
    return failed(kExitFailure);
  } catch (const std::exception& e) {
    fmt::print(stderr, "orbita: run failed: {}\n", e.what());
    return failed(kExitFailure);
  } catch (...) {
    fmt::print(stderr, "orbita: run failed: unknown exception\n");
    return failed(kExitFailure);
  }
  return kExitOk;
}

}  // namespace orbita::app
