// Instantiation of the SPH operator for the quintic kernel (one file per kernel keeps builds
// parallel).
#include "hydro_density.hpp"
#include "hydro_forces.hpp"
#include "hydro_limiter.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_quintic(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::QuinticKernel>(o, b);
}
}  // namespace orbita::sph
