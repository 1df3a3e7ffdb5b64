// Sink creation by the Bate, Bonnell & Price (1995, sec. 2.2) criteria (see sinks.hpp).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "orbita/sim/sinks.hpp"

namespace orbita::sim {

namespace {

struct GroupEnergies {
  double mass = 0, thermal = 0, kinetic = 0, rotational = 0, grav = 0;
  Vec3 com = Vec3::Zero(), vcom = Vec3::Zero(), L = Vec3::Zero();
};

// Energies of the group about its centre of mass. E_th = sum m (3/2) P/rho (the thermal energy
// of a monatomic gas at the particle's pressure; equals m u for gamma = 5/3 and stays defined
// for isothermal equations of state where u is not evolved). E_grav is the pairwise energy with
// Plummer softening by the pair's mean h, standing in for the kernel softening at these scales.
GroupEnergies energies(const sph::GasState& g, const std::vector<std::size_t>& grp, double G) {
  GroupEnergies e;
  for (std::size_t j : grp) {
    e.mass += g.m[j];
    e.com += g.m[j] * Vec3(g.x[j], g.y[j], g.z[j]);
    e.vcom += g.m[j] * Vec3(g.vx[j], g.vy[j], g.vz[j]);
    e.thermal += 1.5 * g.m[j] * g.P[j] / g.rho[j];
  }
  e.com /= e.mass;
  e.vcom /= e.mass;
  for (std::size_t a = 0; a < grp.size(); ++a) {
    const std::size_t j = grp[a];
    const Vec3 r = Vec3(g.x[j], g.y[j], g.z[j]) - e.com;
    const Vec3 v = Vec3(g.vx[j], g.vy[j], g.vz[j]) - e.vcom;
    e.kinetic += 0.5 * g.m[j] * v.squaredNorm();
    const Vec3 l = r.cross(v);
    e.L += g.m[j] * l;
    if (r.squaredNorm() > 0) e.rotational += 0.5 * g.m[j] * l.squaredNorm() / r.squaredNorm();
    for (std::size_t b = a + 1; b < grp.size(); ++b) {
      const std::size_t k = grp[b];
      const double hs = 0.5 * (g.h[j] + g.h[k]);
      const double dx = g.x[j] - g.x[k], dy = g.y[j] - g.y[k], dz = g.z[j] - g.z[k];
      e.grav -= G * g.m[j] * g.m[k] / std::sqrt(dx * dx + dy * dy + dz * dz + hs * hs);
    }
  }
  return e;
}

}  // namespace

std::string create_sink(sph::GasState& g, BodySet& sinks, const SinkParams& p, std::uint64_t id) {
  const std::size_t n = g.size();
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < n; ++i)
    if (g.rho[i] > p.rho_threshold && g.divv[i] < 0) cand.push_back(i);  // (1), (3)
  std::sort(cand.begin(), cand.end(),
            [&](std::size_t a, std::size_t b) { return g.rho[a] > g.rho[b]; });
  if (cand.size() > 8) cand.resize(8);  // the densest few: one sink per call is enough
  const double r2acc = p.radius * p.radius;
  for (std::size_t i : cand) {
    const Vec3 xi(g.x[i], g.y[i], g.z[i]);
    bool near_sink = false;  // (2)
    for (std::size_t k = 0; k < sinks.size(); ++k)
      if ((sinks.points.pos[k] - xi).norm() < 2.0 * std::max(p.radius, sinks.accretion_radius[k]))
        near_sink = true;
    if (near_sink) continue;
    std::vector<std::size_t> grp;
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = g.x[j] - xi.x(), dy = g.y[j] - xi.y(), dz = g.z[j] - xi.z();
      if (dx * dx + dy * dy + dz * dz < r2acc) grp.push_back(j);
    }
    if (grp.size() < 2) continue;
    const GroupEnergies e = energies(g, grp, p.G);  // (4)
    const double alpha = e.thermal / -e.grav, beta = e.rotational / -e.grav;
    if (!(alpha <= 0.5 && alpha + beta <= 1.0 && e.kinetic + e.thermal + e.grav < 0)) continue;
    Vec3 spin = e.L;
    sinks.add(id, e.mass, e.com, e.vcom, spin, p.radius);
    std::vector<char> remove(n, 0);
    for (std::size_t j : grp) remove[j] = 1;
    remove_gas(g, remove);
    std::ostringstream msg;
    msg << "sink " << id << " formed from " << grp.size() << " particles (M = " << e.mass
        << ", alpha = " << alpha << ", beta = " << beta << ")";
    return msg.str();
  }
  return "";
}

}  // namespace orbita::sim
