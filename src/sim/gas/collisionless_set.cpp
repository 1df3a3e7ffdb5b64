#include "orbita/sim/collisionless_set.hpp"

#include <algorithm>
#include <cmath>

namespace orbita::sim {

CollisionlessSet CollisionlessSet::from(const CollisionlessParticles& dark_matter,
                                        const CollisionlessParticles& stars, double eta) {
  CollisionlessSet c;
  c.p = dark_matter;
  c.p.append(stars);
  c.star.assign(c.size(), 0);
  std::fill(c.star.begin() + static_cast<std::ptrdiff_t>(dark_matter.size()), c.star.end(), 1);
  c.active.assign(c.size(), 1);
  c.bin.assign(c.size(), 0);
  c.tick_begin.assign(c.size(), 0);
  c.tick_end.assign(c.size(), 0);
  c.dt_stable.assign(c.size(), INFINITY);
  c.step_accuracy = eta;
  return c;
}

CollisionlessParticles CollisionlessSet::of(CollisionlessType t) const {
  const std::uint8_t want = t == CollisionlessType::stars ? 1 : 0;
  CollisionlessParticles out;
  for (std::size_t i = 0; i < size(); ++i)
    if (star[i] == want) out.append(p, i);
  return out;
}

void CollisionlessSet::zero_active_accelerations() {
  for (std::size_t i = 0; i < size(); ++i)
    if (active[i]) p.ax[i] = p.ay[i] = p.az[i] = 0.0;
}

void CollisionlessSet::update_steps() {
  for (std::size_t i = 0; i < size(); ++i) {
    if (!active[i]) continue;
    const double a = std::sqrt(p.ax[i] * p.ax[i] + p.ay[i] * p.ay[i] + p.az[i] * p.az[i]);
    dt_stable[i] = a > 0 ? std::sqrt(2 * step_accuracy * p.eps[i] / a) : INFINITY;
  }
}

void CollisionlessSet::kick(std::size_t i, double dt) {
  p.vx[i] += dt * p.ax[i];
  p.vy[i] += dt * p.ay[i];
  p.vz[i] += dt * p.az[i];
}

void CollisionlessSet::drift_all(double dt) {
  for (std::size_t i = 0; i < size(); ++i) {
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    p.z[i] += dt * p.vz[i];
  }
}

double CollisionlessSet::min_step() const {
  double lo = INFINITY;
  for (double d : dt_stable) lo = std::min(lo, d);
  return lo;
}

double CollisionlessSet::max_step() const {
  double hi = 0;
  for (double d : dt_stable)
    if (std::isfinite(d)) hi = std::max(hi, d);
  return hi > 0 ? hi : INFINITY;
}

}  // namespace orbita::sim
