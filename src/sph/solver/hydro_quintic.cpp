// Instantiation of the SPH operator for the quintic kernel (one file per kernel keeps builds
// parallel).
#include "orbita/sph/hydro_impl.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_quintic(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::QuinticKernel>(o, b);
}
}  // namespace orbita::sph
