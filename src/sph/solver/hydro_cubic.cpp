// Instantiation of the SPH operator for the cubic kernel (one file per kernel keeps builds
// parallel).
#include "orbita/sph/hydro_impl.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_cubic(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::CubicKernel>(o, b);
}
}  // namespace orbita::sph
