// The drift-kick-drift step of a Jacobi system with many test particles, fused: one parallel
// region per step instead of three (drift, interaction, kick), each block of bodies drifted,
// accelerated and kicked while it is in cache. Test particles feel the massive bodies only, so
// once the massive bodies have drifted (they come first, all inside the first block), every
// other block is independent. The arithmetic per body and the drift's chunks of lanes are those
// of drift() + jacobi_test_particles_interaction() + apply_kick(): the same answer to the bit.
#include <algorithm>
#include <atomic>
#include <cmath>

#include "common/parallel.hpp"
#include "kepler/kepler_batch.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/nbody/coordinates.hpp"
#include "orbita/nbody/gravity.hpp"
#include "wisdom_holman.hpp"

namespace orbita::nbody::detail {

namespace {

constexpr std::size_t kDriftBlock = 256;  // drift()'s block of bodies 1, 2, ...

}  // namespace

bool WisdomHolman::fused_test_particle_step() const {
  return dkd_ && !external_ && opts_.kernel == Kernel::standard &&
         sys_.n - sys_.nm >= kParallelThreshold && sys_.nm <= kDriftBlock;
}

void WisdomHolman::dkd_test_particle_step(double hd, double h, Vec3* x, Vec3* v) const {
  const std::size_t n = sys_.n, nm = sys_.nm;
  std::atomic<std::size_t> failed{0};  // exceptions may not leave an OpenMP region
  auto drift_block = [&](std::size_t first, std::size_t last) {
    const std::size_t bad =
        kepler_drift_batch(last - first, mu_.data() + 1 + first, x + 1 + first, v + 1 + first, hd)
            .failed;
    if (bad) failed += bad;
  };
  // The centre of mass and the first block (every massive body), then their interaction.
  x[0] += hd * v[0];
  drift_block(0, std::min(kDriftBlock, n - 1));
  massive_jacobi_interaction(x);
  acc_[0].setZero();
  for (std::size_t i = 0; i < nm; ++i) v[i] += h * acc_[i];
  const Vec3 R = x[0];
  // Block b holds bodies 1 + [b kDriftBlock, (b + 1) kDriftBlock); block 0 has drifted.
  parallel_blocks(n - 1, kDriftBlock, [&](std::size_t first, std::size_t last) {
    if (first > 0) drift_block(first, last);
    for (std::size_t k = std::max(first + 1, nm); k < last + 1; ++k)
      v[k] += h * test_particle_jacobi_acceleration(attraction_of_massive(x[k] + R), x[k], k);
  });
  if (failed)
    throw RunError("Wisdom-Holman drift: a body has an invalid Kepler orbit (r = 0 or NaN)");
}

}  // namespace orbita::nbody::detail
