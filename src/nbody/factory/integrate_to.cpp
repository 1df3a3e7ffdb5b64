// Default Integrator::integrate_to for fixed-step integrators: steps while the current time is more
// than half a step short of t (the step length is learned from the first step), so that
// t = N dt with round-off in N dt takes exactly N steps.
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody {

void Integrator::integrate_to(double t) {
  double dt = 0.0;
  while (time() < t - 0.5 * dt) {
    const double before = time();
    step();
    dt = time() - before;
    if (!(dt > 0.0)) return;
  }
}

}  // namespace orbita::nbody
