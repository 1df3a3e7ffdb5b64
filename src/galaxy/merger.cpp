#include "orbita/galaxy/merger.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/galaxy/frame.hpp"

namespace orbita::galaxy {

DiscGalaxyParams scaled_galaxy(const DiscGalaxyParams& p, double q) {
  DiscGalaxyParams s = p;
  const double l = std::cbrt(q);
  s.disc_mass *= q, s.bulge_mass *= q, s.halo_mass *= q;
  for (double* len : {&s.disc_scale_length, &s.disc_scale_height, &s.gas_scale_length,
                      &s.gas_scale_height, &s.bulge_scale, &s.halo_scale, &s.virial_radius,
                      &s.halo_truncation_radius, &s.softening_dark_matter, &s.softening_stars})
    *len *= l;
  s.gas_u *= l * l;
  s.seed = p.seed + 100;
  return s;
}

RelativeOrbit parabolic_orbit(double M, double r_p, double r_0) {
  if (!(M > 0 && r_p > 0 && r_0 >= r_p))
    throw InputError("merger: need a positive mass and 0 < pericentre <= separation");
  const double p = 2 * r_p, c = p / r_0 - 1, s = -std::sqrt(std::max(0.0, 1 - c * c));
  const double k = std::sqrt(M / p), vr = k * s, vt = k * (1 + c);
  const Vec3 er(c, s, 0), et(-s, c, 0);
  return {r_0 * er, vr * er + vt * et};
}

double kepler_pericentre(double M, const Vec3& x, const Vec3& v) {
  const Vec3 h = x.cross(v);
  const Vec3 e = v.cross(h) / M - x / x.norm();
  return h.squaredNorm() / (M * (1 + e.norm()));
}

Eigen::Matrix3d disc_orientation(double inclination, double omega) {
  return (Eigen::AngleAxisd(omega, Vec3::UnitZ()) * Eigen::AngleAxisd(inclination, Vec3::UnitX()))
      .toRotationMatrix();
}

GalaxySetup make_merger(const MergerParams& p, sph::SphOptions& o) {
  if (!(p.mass_ratio > 0)) throw InputError("merger: the mass ratio must be positive");
  if (p.galaxy.halo != HaloKind::live) throw InputError("merger: both halos must be live");
  DiscGalaxyParams p1 = p.galaxy;
  DiscGalaxyParams p2 = scaled_galaxy(p.galaxy, p.mass_ratio);
  const auto n = static_cast<double>(p.galaxy.n_particles);
  p1.n_particles = static_cast<std::size_t>(std::llround(n / (1 + p.mass_ratio)));
  p2.n_particles = p.galaxy.n_particles - p1.n_particles;
  GalaxySetup g1 = make_disc_galaxy(p1, o), g2 = make_disc_galaxy(p2, o);
  const double M1 = moments(g1.ic).mass, M2 = moments(g2.ic).mass, M = M1 + M2;
  const RelativeOrbit rel = parabolic_orbit(M, p.pericentre, p.separation);
  // Each galaxy (already in its own centre-of-mass frame) about the common centre of mass.
  move(g1.ic, disc_orientation(p.inclination_1, p.omega_1), -M2 / M * rel.x, -M2 / M * rel.v);
  move(g2.ic, disc_orientation(p.inclination_2, p.omega_2), M1 / M * rel.x, M1 / M * rel.v);
  append(g1.ic, g2.ic);
  to_centre_of_mass_frame(g1.ic);
  number_particles(g1.ic);
  for (int a = 0; a < 3; ++a) {
    const double L = std::max(g1.ic.box.hi[a], g2.ic.box.hi[a]) + p.separation;
    g1.ic.box.lo[a] = -L, g1.ic.box.hi[a] = L;
  }
  return g1;
}

}  // namespace orbita::galaxy
