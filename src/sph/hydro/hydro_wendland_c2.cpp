// Instantiation of the SPH operator for the wendland_c2 kernel (one file per kernel keeps builds
// parallel).
#include "hydro_density.hpp"
#include "hydro_forces.hpp"
#include "hydro_limiter.hpp"

namespace orbita::sph {
std::unique_ptr<Hydro> make_hydro_wendland_c2(const SphOptions& o, const Box& b) {
  return make_hydro_for<kernels::WendlandC2Kernel>(o, b);
}
}  // namespace orbita::sph
