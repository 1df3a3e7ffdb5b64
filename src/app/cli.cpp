// The orbita command line: the only place where exceptions become messages and exit codes:
// 0 success, 2 bad input (scene, option or file), 1 failure during a run, 130 interrupted.
#include "orbita/app/cli.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <exception>
#include <new>

#include "commands.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/run.hpp"
#include "render_command.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

// The one piece of process-wide state: set by SIGINT/SIGTERM so a run stops cleanly after the
// current step (a signal handler can only reach a global). Libraries get it as a pointer.
std::atomic<bool> g_stop_requested{false};
extern "C" void request_stop(int) {
  g_stop_requested.store(true);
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

  try {
    if (*run_cmd) {
      std::signal(SIGINT, request_stop);
      std::signal(SIGTERM, request_stop);
      run.stop = &g_stop_requested;
      return run_command(run);
    }
    if (*check_cmd) return check_command(check);
    if (*info_cmd) return info_command(info_file);
    if (*render_cmd) return render_command(render);
  } catch (const orbita::sim::Interrupted& e) {
    fmt::print(stderr, "\norbita: {}\n", e.what());
    return kExitInterrupted;
  } catch (const orbita::InputError& e) {
    fmt::print(stderr, "orbita: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "orbita: run failed: out of memory\n");
    return kExitFailure;
  } catch (const std::exception& e) {
    fmt::print(stderr, "orbita: run failed: {}\n", e.what());
    return kExitFailure;
  } catch (...) {
    fmt::print(stderr, "orbita: run failed: unknown exception\n");
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace orbita::app
