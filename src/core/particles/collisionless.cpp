#include "orbita/core/collisionless.hpp"

#include <numeric>

namespace orbita {

int gadget_type(CollisionlessType t) {
  return t == CollisionlessType::dark_matter ? 1 : 4;
}

const char* type_name(CollisionlessType t) {
  return t == CollisionlessType::dark_matter ? "dark_matter" : "stars";
}

namespace {

template <class F>
void each_array(CollisionlessParticles& p, F&& f) {
  for (auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.ax, &p.ay, &p.az, &p.m, &p.eps, &p.phi})
    f(*v);
}

}  // namespace

void CollisionlessParticles::resize(std::size_t n) {
  id.resize(n);
  each_array(*this, [n](std::vector<double>& v) { v.resize(n, 0.0); });
}

void CollisionlessParticles::append(const CollisionlessParticles& o, std::size_t i) {
  id.push_back(o.id[i]);
  const CollisionlessParticles* src = &o;
  std::size_t k = 0;
  const std::vector<double>* from[] = {&src->x,  &src->y,  &src->z,   &src->vx,
                                       &src->vy, &src->vz, &src->ax,  &src->ay,
                                       &src->az, &src->m,  &src->eps, &src->phi};
  each_array(*this, [&](std::vector<double>& v) { v.push_back((*from[k++])[i]); });
}

void CollisionlessParticles::append(const CollisionlessParticles& o) {
  for (std::size_t i = 0; i < o.size(); ++i) append(o, i);
}

double CollisionlessParticles::total_mass() const {
  return std::accumulate(m.begin(), m.end(), 0.0);
}

ParticleGroupView CollisionlessParticles::view(CollisionlessType t) const {
  ParticleGroupView g =
      moving_particles_view(type_name(t), size(), id.data(), x, y, z, vx, vy, vz, m);
  g.fields.push_back(scalar_field(
      {"Softenings", dim::length,
       "Gravitational softening length (kernel h; Newtonian beyond the kernel's support)"},
      eps));
  g.fields.push_back(scalar_field(
      {"Potentials", dim::specific_energy, "Specific gravitational potential (self and external)"},
      phi));
  g.fields.push_back(
      vector_field({"Acceleration", dim::acceleration, "Gravitational acceleration"}, ax, ay, az));
  return g;
}

}  // namespace orbita
