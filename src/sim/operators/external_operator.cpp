#include "external_operator.hpp"

namespace orbita::sim {

void ExternalOperator::accelerate(sph::GasState& g) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!g.active[i]) continue;
    const Vec3 a = m_.acceleration(Vec3(g.x[i], g.y[i], g.z[i]));
    g.ax[i] += a[0], g.ay[i] += a[1], g.az[i] += a[2];
  }
}

void ExternalOperator::accelerate(CollisionlessSet& c) {
  CollisionlessParticles& p = c.p;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.active[i]) continue;
    const Vec3 a = m_.acceleration(Vec3(p.x[i], p.y[i], p.z[i]));
    p.ax[i] += a[0], p.ay[i] += a[1], p.az[i] += a[2];
  }
}

// The driver zeroes the collisionless particles' Potentials before the operators add theirs.
void ExternalOperator::add_potential(const sph::GasState& g, Conserved& c) const {
  double E = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    E += g.m[i] * m_.potential(Vec3(g.x[i], g.y[i], g.z[i]));
  if (coll_) {
    CollisionlessParticles& p = coll_->p;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double phi = m_.potential(Vec3(p.x[i], p.y[i], p.z[i]));
      p.phi[i] += phi;
      if (count_coll_energy_) E += p.m[i] * phi;
    }
  }
  c.potential += E;
}

}  // namespace orbita::sim
