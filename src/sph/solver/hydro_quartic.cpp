// Instantiation of the SPH operator for the quartic kernel (one file per kernel keeps builds
// parallel).
#include "orbita/sph/hydro_impl.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_quartic(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::QuarticKernel>(o, b);
}
}  // namespace orbita::sph
