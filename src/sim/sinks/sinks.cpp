// Sink bookkeeping and removal of gas particles.
#include "orbita/sim/sinks.hpp"

namespace orbita::sim {

void Sinks::add(std::uint64_t id, double m, const Vec3& x, const Vec3& v, const Vec3& s, double r) {
  points.add("sink" + std::to_string(id), m, 0.0, x, v);
  points.id.back() = id;
  spin.push_back(s);
  radius.push_back(r);
}

double Sinks::mass() const {
  double M = 0;
  for (double m : points.mass) M += m;
  return M;
}

Vec3 Sinks::momentum() const {
  Vec3 p = Vec3::Zero();
  for (std::size_t k = 0; k < size(); ++k) p += points.mass[k] * points.vel[k];
  return p;
}

Vec3 Sinks::angular_momentum() const {
  Vec3 L = Vec3::Zero();
  for (std::size_t k = 0; k < size(); ++k)
    L += points.mass[k] * points.pos[k].cross(points.vel[k]) + spin[k];
  return L;
}

void remove_gas(sph::GasState& g, const std::vector<char>& remove) {
  const std::size_t n = g.size();
  const auto arrays = g.named_arrays();
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (remove[i]) continue;
    if (k != i) {
      g.id[k] = g.id[i];
      for (const auto& [name, a] : arrays) (*a)[k] = (*a)[i];
    }
    ++k;
  }
  g.id.resize(k);
  for (const auto& [name, a] : arrays) a->resize(k);
  // The integrator's flags (all 1 between steps) and block clocks (meaningless between steps)
  // only need the new length.
  g.active.assign(k, 1);
  g.bin.assign(k, 0);
  g.tick_begin.assign(k, 0);
  g.tick_end.assign(k, 0);
}

}  // namespace orbita::sim
