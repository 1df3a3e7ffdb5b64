// SPH throughput on the Sedov blast (the Phantom/SWIFT benchmark problem).
//
//   bench_sph [--sizes 32,64] [--threads 1,2] [--steps N] [--big] [--kernel cubic]
//             [--warmup individual|global] [--t-warm 0.005]
//   bench_sph --timesteps [--sizes 32] [--threads 2] [--t-end 0.02] [--outputs 10]
//
// For each lattice size n^3: runs the blast to t = 0.005 (so that the shock is resolved and h
// varies; by default with individual time steps, which costs ~1-3 updates per particle instead
// of ~N^(1/3) full steps), then for each thread count times `steps` global steps from that state
// (default: 1e7 / N steps clamped to 3..20, i.e. 20 steps up to 64^3 and 5 at 128^3) and reports
// particle-steps/s, force-loop pair interactions/s, both also per CPU-second, time per phase
// (orbita::PhaseTimers) and bytes per particle (sedov_throughput.hpp). --big adds 128^3. Reference
// (same machine kind): Phantom, 44,928 particles, cubic kernel, 2 threads: 1.56e5 particle-steps/s.
// --timesteps instead runs the blast from t = 0 with global and with individual time steps and
// reports particle updates per second and the work saved (timestep_comparison.hpp).
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "orbita/kernels/kernels.hpp"
#include "sedov_throughput.hpp"
#include "timestep_comparison.hpp"

using namespace orbita::sph;
namespace kernels = orbita::kernels;

namespace {

std::vector<int> parse_list(const char* s) {
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stoi(item));
  return v;
}

bench::Warmup parse_warmup(const std::string& s) {
  if (s == "individual") return bench::Warmup::individual;
  if (s == "global") return bench::Warmup::global;
  std::fprintf(stderr, "--warmup must be individual or global, not %s\n", s.c_str());
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{32, 64};
  bench::ThroughputParams tp;
  bool timesteps = false;
  double t_end = 0.02;
  int outputs = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "missing value after %s\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--sizes")
      sizes = parse_list(next());
    else if (a == "--threads")
      tp.threads = parse_list(next());
    else if (a == "--steps")
      tp.steps = std::atoi(next());
    else if (a == "--big")
      sizes.push_back(128);
    else if (a == "--kernel")
      tp.kernel = kernels::parse_kernel(next());
    else if (a == "--warmup")
      tp.warmup = parse_warmup(next());
    else if (a == "--t-warm")
      tp.t_warm = std::atof(next());
    else if (a == "--timesteps")
      timesteps = true;
    else if (a == "--t-end")
      t_end = std::atof(next());
    else if (a == "--outputs")
      outputs = std::atoi(next());
    else {
      std::fprintf(stderr,
                   "usage: bench_sph [--sizes 32,64] [--threads 1,2] [--steps N] [--big] "
                   "[--kernel NAME] [--warmup individual|global] [--t-warm T]\n"
                   "       bench_sph --timesteps [--sizes N] [--threads T] [--t-end T] "
                   "[--outputs K]\n");
      return 2;
    }
  }
  if (tp.threads.empty() || sizes.empty()) return 2;
  for (int n : sizes) {
    if (timesteps) {
      for (int t : tp.threads) bench::compare_timesteps(n, t, t_end, outputs);
    } else {
      tp.n = n;
      bench::sedov_throughput(tp);
    }
  }
  return 0;
}
