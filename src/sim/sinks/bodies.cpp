#include "orbita/sim/bodies.hpp"

#include <Eigen/Geometry>

namespace orbita::sim {

void BodySet::add(std::uint64_t id, double m, const Vec3& x, const Vec3& v, const Vec3& s,
                  double r_acc) {
  points.add("sink" + std::to_string(id), m, 0.0, x, v);
  points.id.back() = id;
  spin.push_back(s);
  accretion_radius.push_back(r_acc);
}

Conserved kinematic_totals(const sph::GasState& g, const BodySet& b) {
  Conserved c;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 v(g.vx[i], g.vy[i], g.vz[i]), x(g.x[i], g.y[i], g.z[i]);
    c.kinetic += 0.5 * g.m[i] * v.squaredNorm();
    c.thermal += g.m[i] * g.u[i];
    c.momentum += g.m[i] * v;
    c.angular_momentum += g.m[i] * x.cross(v);
    c.mass += g.m[i];
  }
  const PointMasses& p = b.points;
  for (std::size_t k = 0; k < p.size(); ++k) {
    c.kinetic += 0.5 * p.mass[k] * p.vel[k].squaredNorm();
    c.momentum += p.mass[k] * p.vel[k];
    c.angular_momentum += p.mass[k] * p.pos[k].cross(p.vel[k]) + b.spin[k];
    c.mass += p.mass[k];
  }
  return c;
}

}  // namespace orbita::sim
