#pragma once
// Sedov-blast throughput of the SPH solver with global time steps (sedov_throughput.cpp).
#include <vector>

#include "orbita/kernels/kind.hpp"

namespace orbita::sph::bench {

// How the blast is brought to the time at which the steps are timed.
//   individual: block (power-of-two) steps, so only the hot centre takes the tiny early steps
//               (the step of the injected particles scales as N^(-5/6): at 128^3 the global-step
//               warm-up alone costs ~90 full steps, ~1000 CPU-seconds);
//   global:     the same global steps as the timed ones.
enum class Warmup { individual, global };

struct ThroughputParams {
  int n = 32;  // n^3 particles on a cubic lattice
  std::vector<int> threads{1, 2};
  int steps = 0;          // timed steps; 0: 1e7 / N clamped to 3..20
  double t_warm = 0.005;  // the timed steps start here (shock radius ~0.14)
  kernels::KernelKind kernel = kernels::KernelKind::cubic;
  Warmup warmup = Warmup::individual;
};

// Sets up the n^3 blast, advances it to t_warm once (on the largest thread count), then for
// each thread count times `steps` global steps from a copy of that state and prints
// particle-steps per wall and per CPU second, pair interactions per second, the phase split and
// the memory per particle.
void sedov_throughput(const ThroughputParams& p);

}  // namespace orbita::sph::bench
