// fuzz_cli: generates the scene and damaged-snapshot corpora from a seed and runs every case
// through orbita::app::cli_main in a forked child (tests/fuzz/README section of the main README).
//
//   fuzz_cli scenes|snapshots [--source DIR] [--work DIR] [--seed N] [--per-scene N]
//            [--per-snapshot N] [--render-every N] [--timeout S] [--keep]
//
// Exits 1 if any case ended in a signal, a hang, a sanitizer report, an exit code outside
// {0, 1, 2} or an error exit without an "orbita:" message; failing cases stay in the work
// directory with a command line that reruns them with the real orbita executable.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "orbita/test_support/scratch.hpp"
#include "orbita_fuzz.hpp"

using namespace orbita_fuzz;
namespace fs = std::filesystem;

namespace {

Options parse(int argc, char** argv) {
  Options o;
  if (argc < 2) throw std::runtime_error("usage: fuzz_cli scenes|snapshots [options]");
  o.corpus = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--source")
      o.source = value();
    else if (a == "--work")
      o.work = value();
    else if (a == "--seed")
      o.seed = std::stoull(value());
    else if (a == "--per-scene")
      o.per_scene = std::stoi(value());
    else if (a == "--per-snapshot")
      o.per_snapshot = std::stoi(value());
    else if (a == "--render-every")
      o.render_every = std::max(1, std::stoi(value()));
    else if (a == "--timeout")
      o.limits.seconds = std::stod(value());
    else if (a == "--keep")
      o.keep = true;
    else
      throw std::runtime_error("unknown option " + a);
  }
  // The default goes under the process's scratch root (removed at exit); --work stays as given.
  if (o.work.empty()) o.work = orbita_test::scratch_root() / ("fuzz_" + o.corpus);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Options o = parse(argc, argv);
    if (sanitized_build()) o.limits.address_space = 0;
    fs::remove_all(o.work);
    fs::create_directories(o.work);
    const auto t0 = std::chrono::steady_clock::now();
    Runner runner(o.limits, ORBITA_FUZZ_EXE);
    std::cout << "fuzz_cli " << o.corpus << ": seed " << o.seed << ", work dir " << o.work.string()
              << ", " << o.limits.seconds << " s per case, address space "
              << (o.limits.address_space ? std::to_string(o.limits.address_space >> 20) + " MiB"
                                         : std::string("unbounded (sanitizer build: ASAN_OPTIONS)"))
              << "\n";
    if (o.corpus == "scenes")
      run_scene_corpus(o, runner);
    else if (o.corpus == "snapshots")
      run_snapshot_corpus(o, runner);
    else
      throw std::runtime_error("unknown corpus " + o.corpus);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    runner.print_summary(o.corpus + " corpus");
    std::cout << "  " << secs << " s wall\n";
    if (runner.failures() == 0 && !o.keep)
      fs::remove_all(o.work);
    else
      orbita_test::keep_scratch();  // the failing cases (or --keep's) outlive the process
    return runner.failures() == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "fuzz_cli: " << e.what() << "\n";
    return 3;
  }
}
