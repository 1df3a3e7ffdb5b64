#include "encounters.hpp"

#include <cmath>
#include <cstdio>

namespace orbita::nbody::detail {

double hill_radius(double m0, double mi, const Vec3& xi, const Vec3& x0) {
  return (xi - x0).norm() * std::cbrt(mi / m0);
}

bool any_close_encounter(const double* m, std::size_t nm, std::size_t n, const Vec3* x,
                         const Vec3* v, double f, double lookahead) {
  for (std::size_t i = 1; i < nm; ++i) {
    const double Ri = hill_radius(m[0], m[i], x[i], x[0]);
    for (std::size_t j = i + 1; j < n; ++j) {
      const double Rj = j < nm ? hill_radius(m[0], m[j], x[j], x[0]) : 0.0;
      const double reach = f * std::max(Ri, Rj) + (v[i] - v[j]).norm() * lookahead;
      if ((x[i] - x[j]).squaredNorm() < reach * reach) return true;
    }
  }
  return false;
}

namespace {

std::string format_distance(double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", r);
  return buf;
}

}  // namespace

std::vector<Event> collide_and_eject(PointMasses& b, double t, double G, double ejection_distance) {
  std::vector<Event> events;
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < b.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < b.size() && !merged; ++j) {
        const double reach = b.radius[i] + b.radius[j];
        if (!(reach > 0.0) || (b.pos[i] - b.pos[j]).norm() >= reach) continue;
        if (b.mass[i] == 0.0 && b.mass[j] == 0.0) continue;  // test particles pass through
        // The heavier body survives; the merger conserves mass, momentum and the centre of mass.
        const std::size_t keep = b.mass[i] >= b.mass[j] ? i : j, gone = keep == i ? j : i;
        const double m = b.mass[keep] + b.mass[gone];
        b.pos[keep] = (b.mass[keep] * b.pos[keep] + b.mass[gone] * b.pos[gone]) / m;
        b.vel[keep] = (b.mass[keep] * b.vel[keep] + b.mass[gone] * b.vel[gone]) / m;
        b.radius[keep] = std::cbrt(std::pow(b.radius[keep], 3) + std::pow(b.radius[gone], 3));
        b.mass[keep] = m;
        events.push_back(
            {Event::Kind::collision, t, b.name[gone] + " merged into " + b.name[keep]});
        b.remove(gone);
        merged = true;
      }
    }
  }
  if (ejection_distance > 0.0) {
    double M = 0.0;
    Vec3 com = Vec3::Zero();
    for (std::size_t i = 0; i < b.size(); ++i) {
      M += b.mass[i];
      com += b.mass[i] * b.pos[i];
    }
    com /= M;
    for (std::size_t i = b.size(); i-- > 1;) {
      const double d = (b.pos[i] - com).norm();
      if (d <= ejection_distance) continue;
      const double r = (b.pos[i] - b.pos[0]).norm();
      const double energy =
          0.5 * (b.vel[i] - b.vel[0]).squaredNorm() - G * (b.mass[0] + b.mass[i]) / r;
      if (energy <= 0.0) continue;  // bound: it will come back
      events.push_back(
          {Event::Kind::ejection, t, b.name[i] + " ejected (r = " + format_distance(d) + ")"});
      b.remove(i);
    }
  }
  return events;
}

}  // namespace orbita::nbody::detail
