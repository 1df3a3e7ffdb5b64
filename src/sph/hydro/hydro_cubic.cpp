// Instantiation of the SPH operator for the cubic kernel (one file per kernel keeps builds
// parallel).
#include "hydro_density.hpp"
#include "hydro_forces.hpp"
#include "hydro_limiter.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_cubic(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::CubicKernel>(o, b);
}
}  // namespace orbita::sph
