// Accretion of bound gas inside the accretion radius (Bate, Bonnell & Price 1995, sec. 2.3).
#include <algorithm>
#include <cmath>

#include "orbita/sim/sinks.hpp"

namespace orbita::sim {

namespace {

// Adds particle j to point k, conserving mass, momentum and angular momentum (spin absorbs the
// orbital angular momentum about the new centre of mass).
void absorb(const sph::GasState& g, std::size_t j, PointMasses& p, std::size_t k, Vec3& spin) {
  const double M = p.mass[k], m = g.m[j], Mn = M + m;
  const Vec3 xj(g.x[j], g.y[j], g.z[j]), vj(g.vx[j], g.vy[j], g.vz[j]);
  const Vec3 x = p.pos[k], v = p.vel[k];
  const Vec3 xn = (M * x + m * xj) / Mn, vn = (M * v + m * vj) / Mn;
  spin += M * (x - xn).cross(v - vn) + m * (xj - xn).cross(vj - vn);
  p.mass[k] = Mn;
  p.pos[k] = xn;
  p.vel[k] = vn;
}

}  // namespace

std::size_t accrete(sph::GasState& g, BodySet& bodies, double G) {
  PointMasses& points = bodies.points;
  const std::vector<double>& r_acc = bodies.accretion_radius;
  const std::size_t n = g.size(), np = points.size();
  if (np == 0 || n == 0) return 0;
  // Every particle is tested against the bodies as they are before this pass, so the outcome
  // does not depend on the order of the particles (nor on how ranks share them out); then the
  // accreted ones are absorbed, whose final sums are the same in any order.
  std::vector<std::size_t> into(n, np);
  std::size_t count = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const Vec3 xj(g.x[j], g.y[j], g.z[j]), vj(g.vx[j], g.vy[j], g.vz[j]);
    // The nearest body whose radius contains j and to which j is bound.
    double best_r = INFINITY;
    for (std::size_t k = 0; k < np; ++k) {
      if (!(r_acc[k] > 0)) continue;
      const double r = (xj - points.pos[k]).norm();
      if (r >= r_acc[k] || r >= best_r) continue;
      // Specific two-body energy: bound when v^2/2 < G (M + m) / r.
      const double e = 0.5 * (vj - points.vel[k]).squaredNorm() -
                       G * (points.mass[k] + g.m[j]) / std::max(r, 1e-300);
      if (e < 0) into[j] = k, best_r = r;
    }
    count += into[j] != np;
  }
  if (count == 0) return 0;
  std::vector<char> remove(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    if (into[j] == np) continue;
    absorb(g, j, points, into[j], bodies.spin[into[j]]);
    remove[j] = 1;
  }
  remove_gas(g, remove);
  return count;
}

}  // namespace orbita::sim
