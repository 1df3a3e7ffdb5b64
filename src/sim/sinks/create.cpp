// Sink creation by the Bate, Bonnell & Price (1995, sec. 2.2) criteria (see sinks.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "orbita/sim/sinks.hpp"

namespace orbita::sim {

namespace {

constexpr std::size_t kCandidates = 8;  // the densest few: one sink per call is enough

// The fields of a candidate group that its energies need, one row per particle.
struct Group {
  static constexpr std::size_t kWidth = 10;  // m, x, y, z, vx, vy, vz, P, rho, h
  std::vector<double> rows;
  std::size_t size() const { return rows.size() / kWidth; }
  const double* operator[](std::size_t a) const { return &rows[kWidth * a]; }
  void add(const sph::GasState& g, std::size_t j) {
    rows.insert(rows.end(), {g.m[j], g.x[j], g.y[j], g.z[j], g.vx[j], g.vy[j], g.vz[j], g.P[j],
                             g.rho[j], g.h[j]});
  }
};

struct GroupEnergies {
  double mass = 0, thermal = 0, kinetic = 0, rotational = 0, grav = 0;
  Vec3 com = Vec3::Zero(), vcom = Vec3::Zero(), L = Vec3::Zero();
};

// Energies of the group about its centre of mass. E_th = sum m (3/2) P/rho (the thermal energy
// of a monatomic gas at the particle's pressure; equals m u for gamma = 5/3 and stays defined
// for isothermal equations of state where u is not evolved). E_grav is the pairwise energy with
// Plummer softening by the pair's mean h, standing in for the kernel softening at these scales.
GroupEnergies energies(const Group& grp, double G) {
  GroupEnergies e;
  auto pos = [](const double* r) { return Vec3(r[1], r[2], r[3]); };
  auto vel = [](const double* r) { return Vec3(r[4], r[5], r[6]); };
  for (std::size_t a = 0; a < grp.size(); ++a) {
    const double* r = grp[a];
    e.mass += r[0];
    e.com += r[0] * pos(r);
    e.vcom += r[0] * vel(r);
    e.thermal += 1.5 * r[0] * r[7] / r[8];
  }
  e.com /= e.mass;
  e.vcom /= e.mass;
  for (std::size_t a = 0; a < grp.size(); ++a) {
    const double* j = grp[a];
    const Vec3 r = pos(j) - e.com;
    const Vec3 v = vel(j) - e.vcom;
    e.kinetic += 0.5 * j[0] * v.squaredNorm();
    const Vec3 l = r.cross(v);
    e.L += j[0] * l;
    if (r.squaredNorm() > 0) e.rotational += 0.5 * j[0] * l.squaredNorm() / r.squaredNorm();
    for (std::size_t b = a + 1; b < grp.size(); ++b) {
      const double* k = grp[b];
      const double hs = 0.5 * (j[9] + k[9]);
      const double dx = j[1] - k[1], dy = j[2] - k[2], dz = j[3] - k[3];
      e.grav -= G * j[0] * k[0] / std::sqrt(dx * dx + dy * dy + dz * dz + hs * hs);
    }
  }
  return e;
}

// The densest candidates (1), (3) over all ranks, densest first: their positions.
std::vector<Vec3> candidates(const sph::GasState& g, const SinkParams& p, const par::Comm* comm) {
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.rho[i] > p.rho_threshold && g.divv[i] < 0) cand.push_back(i);
  std::sort(cand.begin(), cand.end(),
            [&](std::size_t a, std::size_t b) { return g.rho[a] > g.rho[b]; });
  if (cand.size() > kCandidates) cand.resize(kCandidates);
  std::vector<Vec3> out;
  if (!comm || comm->size() == 1) {
    for (std::size_t i : cand) out.emplace_back(g.x[i], g.y[i], g.z[i]);
    return out;
  }
  // Every rank's candidates as rows (rho, id, x, y, z), ordered by density and then id (a
  // total order, so every rank picks the same ones).
  std::vector<double> mine, all;
  std::vector<int> counts;
  for (std::size_t i : cand)
    mine.insert(mine.end(), {g.rho[i], static_cast<double>(g.id[i]), g.x[i], g.y[i], g.z[i]});
  comm->allgather(mine, all, counts);
  std::vector<std::size_t> rows(all.size() / 5);
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = 5 * r;
  std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) {
    return all[a] != all[b] ? all[a] > all[b] : all[a + 1] < all[b + 1];
  });
  if (rows.size() > kCandidates) rows.resize(kCandidates);
  for (std::size_t r : rows) out.emplace_back(all[r + 2], all[r + 3], all[r + 4]);
  return out;
}

}  // namespace

std::string create_sink(sph::GasState& g, BodySet& sinks, const SinkParams& p, std::uint64_t id,
                        const par::Comm* comm) {
  const std::size_t n = g.size();
  const bool ranks = comm && comm->size() > 1;
  const double r2acc = p.radius * p.radius;
  for (const Vec3& xi : candidates(g, p, comm)) {
    bool near_sink = false;  // (2)
    for (std::size_t k = 0; k < sinks.size(); ++k)
      if ((sinks.points.pos[k] - xi).norm() < 2.0 * std::max(p.radius, sinks.accretion_radius[k]))
        near_sink = true;
    if (near_sink) continue;
    std::vector<char> member(n, 0);
    Group grp;
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = g.x[j] - xi.x(), dy = g.y[j] - xi.y(), dz = g.z[j] - xi.z();
      if (dx * dx + dy * dy + dz * dz < r2acc) member[j] = 1, grp.add(g, j);
    }
    if (ranks) {  // the group's members on every rank, in rank order
      std::vector<int> counts;
      std::vector<double> mine = std::move(grp.rows);
      comm->allgather(mine, grp.rows, counts);
    }
    if (grp.size() < 2) continue;
    const GroupEnergies e = energies(grp, p.G);  // (4)
    const double alpha = e.thermal / -e.grav, beta = e.rotational / -e.grav;
    if (!(alpha <= 0.5 && alpha + beta <= 1.0 && e.kinetic + e.thermal + e.grav < 0)) continue;
    sinks.add(id, e.mass, e.com, e.vcom, e.L, p.radius);
    remove_gas(g, member);
    std::ostringstream msg;
    msg << "sink " << id << " formed from " << grp.size() << " particles (M = " << e.mass
        << ", alpha = " << alpha << ", beta = " << beta << ")";
    return msg.str();
  }
  return "";
}

}  // namespace orbita::sim
