// Default Integrator::state_finite: the synchronised state's values (correct for any integrator,
// as dear as an output; the fixed-step ones override it with a pass over their own arrays).
#include <cmath>

#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody {

bool Integrator::state_finite() const {
  const PointMasses b = synchronised();
  double s = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    s += b.mass[k] * 0.0;
    if (k < b.pos.size()) s += (b.pos[k].x() + b.pos[k].y() + b.pos[k].z()) * 0.0;
    if (k < b.vel.size()) s += (b.vel[k].x() + b.vel[k].y() + b.vel[k].z()) * 0.0;
  }
  return s == 0.0;
}

}  // namespace orbita::nbody
