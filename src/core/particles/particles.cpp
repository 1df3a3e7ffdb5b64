#include "orbita/core/particles.hpp"

namespace orbita {

void PointMasses::add(std::string n, double m, double r, const Vec3& x, const Vec3& v) {
  const std::uint64_t next_id = id.empty() ? 1 : id.back() + 1;
  name.push_back(std::move(n));
  id.push_back(next_id);
  mass.push_back(m);
  radius.push_back(r);
  pos.push_back(x);
  vel.push_back(v);
  acc.push_back(Vec3::Zero());
}

void PointMasses::remove(std::size_t i) {
  name.erase(name.begin() + i);
  id.erase(id.begin() + i);
  mass.erase(mass.begin() + i);
  radius.erase(radius.begin() + i);
  pos.erase(pos.begin() + i);
  vel.erase(vel.begin() + i);
  acc.erase(acc.begin() + i);
}

std::size_t PointMasses::massive_count() const {
  std::size_t n = 0;
  for (double m : mass) n += m > 0.0;
  return n;
}

ParticleGroupView PointMasses::view() const {
  ParticleGroupView g;
  g.kind = "point_masses";
  g.count = size();
  g.ids = id.data();
  auto vec = [&](FieldInfo info, const std::vector<Vec3>& v) {
    const double* p = v.empty() ? nullptr : v.front().data();
    return FieldView{std::move(info), 3, {p, p ? p + 1 : nullptr, p ? p + 2 : nullptr}, 3};
  };
  g.fields.push_back(vec({"Coordinates", dim::length, "Position (barycentric frame)"}, pos));
  g.fields.push_back(vec({"Velocities", dim::velocity, "Velocity (barycentric frame)"}, vel));
  g.fields.push_back(scalar_field({"Masses", dim::mass, "Mass (0 for test particles)"}, mass));
  g.fields.push_back(
      scalar_field({"Radius", dim::length, "Physical radius (0 for points)"}, radius));
  g.fields.push_back(vec({"Acceleration", dim::acceleration, "Gravitational acceleration"}, acc));
  return g;
}

void GasParticles::resize(std::size_t n) {
  id.resize(n);
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &m, &h, &rho, &P, &u})
    v->resize(n, 0.0);
}

ParticleGroupView GasParticles::view() const {
  return gas_view_of(*this);
}

}  // namespace orbita
