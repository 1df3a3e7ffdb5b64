#include "orbita/galaxy/frame.hpp"

#include <algorithm>
#include <stdexcept>

namespace orbita::galaxy {
using sph::GasState;

namespace {

// Calls fn(x, y, z, vx, vy, vz, m) with the arrays of each particle set of `ic`.
template <class IC, class Fn>
void each_set(IC& ic, Fn&& fn) {
  fn(ic.gas.x, ic.gas.y, ic.gas.z, ic.gas.vx, ic.gas.vy, ic.gas.vz, ic.gas.m);
  for (auto* p : {&ic.dark_matter, &ic.stars}) fn(p->x, p->y, p->z, p->vx, p->vy, p->vz, p->m);
}

struct Sums {
  double m = 0;
  Vec3 mx = Vec3::Zero(), mv = Vec3::Zero();
  template <class V>
  void add(const V& x, const V& y, const V& z, const V& vx, const V& vy, const V& vz, const V& m) {
    for (std::size_t i = 0; i < m.size(); ++i) {
      this->m += m[i];
      mx += m[i] * Vec3(x[i], y[i], z[i]);
      mv += m[i] * Vec3(vx[i], vy[i], vz[i]);
    }
  }
  Moments result() const { return m > 0 ? Moments{m, mx / m, mv / m} : Moments{}; }
};

template <class V>
void transform(V& x, V& y, V& z, V& vx, V& vy, V& vz, const Eigen::Matrix3d& R, const Vec3& dx,
               const Vec3& dv) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 p = R * Vec3(x[i], y[i], z[i]) + dx, v = R * Vec3(vx[i], vy[i], vz[i]) + dv;
    x[i] = p[0], y[i] = p[1], z[i] = p[2];
    vx[i] = v[0], vy[i] = v[1], vz[i] = v[2];
  }
}

}  // namespace

Moments moments(const sph::InitialConditions& ic) {
  Sums s;
  each_set(ic, [&](const auto&... a) { s.add(a...); });
  return s.result();
}

Moments moments(const CollisionlessParticles& p) {
  Sums s;
  s.add(p.x, p.y, p.z, p.vx, p.vy, p.vz, p.m);
  return s.result();
}

void move(sph::InitialConditions& ic, const Eigen::Matrix3d& R, const Vec3& dx, const Vec3& dv) {
  each_set(ic, [&](auto& x, auto& y, auto& z, auto& vx, auto& vy, auto& vz, auto&) {
    transform(x, y, z, vx, vy, vz, R, dx, dv);
  });
}

void to_centre_of_mass_frame(sph::InitialConditions& ic) {
  const Moments c = moments(ic);
  move(ic, Eigen::Matrix3d::Identity(), -c.centre, -c.velocity);
}

void to_centre_of_mass_frame(CollisionlessParticles& p) {
  const Moments c = moments(p);
  transform(p.x, p.y, p.z, p.vx, p.vy, p.vz, Eigen::Matrix3d::Identity(), -c.centre, -c.velocity);
}

void number_particles(sph::InitialConditions& ic) {
  std::uint64_t next = 0;
  for (auto& id : ic.gas.id) id = next++;
  for (auto& id : ic.dark_matter.id) id = next++;
  for (auto& id : ic.stars.id) id = next++;
}

void append(sph::InitialConditions& a, const sph::InitialConditions& b) {
  a.dark_matter.append(b.dark_matter);
  a.stars.append(b.stars);
  GasState& g = a.gas;
  const std::size_t n0 = g.size(), nb = b.gas.size();
  g.resize(n0 + nb);
  // Every named double array and the ids; the integer timestep arrays are filled by resize().
  // Both sets of initial conditions have the same arrays in use (setups leave the optional ones
  // empty).
  auto dst = g.named_arrays();
  const auto src = b.gas.named_arrays();
  if (dst.size() != src.size())
    throw std::logic_error("append: the gas of the two initial conditions has other arrays");
  for (std::size_t k = 0; k < dst.size(); ++k)
    std::copy(src[k].second->begin(), src[k].second->end(), dst[k].second->begin() + n0);
  std::copy(b.gas.id.begin(), b.gas.id.end(), g.id.begin() + n0);
}

}  // namespace orbita::galaxy
