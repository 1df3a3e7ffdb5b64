#include "orbita/sim/diagnostics.hpp"

#include <cmath>
#include <limits>

#include "orbita/nbody/elements.hpp"

namespace orbita::sim {

Conserved point_mass_diagnostics(const PointMasses& b) {
  Conserved d;
  const std::size_t n = b.size();
  for (std::size_t i = 0; i < n; ++i) {
    d.kinetic += 0.5 * b.mass[i] * b.vel[i].squaredNorm();
    d.mass += b.mass[i];
    d.momentum += b.mass[i] * b.vel[i];
    d.angular_momentum += b.mass[i] * b.pos[i].cross(b.vel[i]);
    for (std::size_t j = i + 1; j < n; ++j)
      if (b.mass[i] > 0 && b.mass[j] > 0)
        d.potential -= b.mass[i] * b.mass[j] / (b.pos[i] - b.pos[j]).norm();
  }
  return d;
}

io::OrbitsRow orbits_row(double t, const PointMasses& b, const std::vector<std::uint64_t>& ids) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = ids.size();
  io::OrbitsRow r;
  r.time = t;
  r.position.assign(n, Vec3::Constant(nan));
  r.velocity.assign(n, Vec3::Constant(nan));
  for (auto* v : {&r.semi_major_axis, &r.eccentricity, &r.inclination, &r.longitude_of_node,
                  &r.argument_of_pericentre, &r.mean_anomaly})
    v->assign(n, nan);
  for (std::size_t k = 0; k < b.size(); ++k) {
    std::size_t slot = n;
    for (std::size_t s = 0; s < n; ++s)
      if (ids[s] == b.id[k]) slot = s;
    if (slot == n) continue;
    r.position[slot] = b.pos[k];
    r.velocity[slot] = b.vel[k];
    if (k == 0 || b.size() < 2) continue;
    const double mu = b.mass[0] + b.mass[k];
    if (!(mu > 0)) continue;
    const auto el = nbody::cartesian_to_elements(mu, b.pos[k] - b.pos[0], b.vel[k] - b.vel[0]);
    r.semi_major_axis[slot] = el.a;
    r.eccentricity[slot] = el.e;
    r.inclination[slot] = el.inc;
    r.longitude_of_node[slot] = el.Omega;
    r.argument_of_pericentre[slot] = el.omega;
    r.mean_anomaly[slot] = el.M;
  }
  return r;
}

}  // namespace orbita::sim
