// Instantiation of the SPH operator for the gaussian kernel (one file per kernel keeps builds
// parallel).
#include "orbita/sph/hydro_impl.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_gaussian(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::GaussianKernel>(o, b);
}
}  // namespace orbita::sph
