// Instantiation of the SPH operator for the quartic kernel (one file per kernel keeps builds
// parallel).
#include "hydro_density.hpp"
#include "hydro_forces.hpp"
#include "hydro_limiter.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_quartic(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::QuarticKernel>(o, b);
}
}  // namespace orbita::sph
