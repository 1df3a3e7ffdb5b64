// Democratic heliocentric state and the kick, jump and free Kepler drift of the hybrid splitting
// (equations in democratic_split.hpp).
#include "democratic_split.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "common/parallel.hpp"
#include "kepler/kepler_batch.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/nbody/coordinates.hpp"
#include "orbita/nbody/gravity.hpp"
#include "orbita/nbody/kepler.hpp"

namespace orbita::nbody::detail {

void DemocraticState::from_bodies(const PointMasses& b) {
  sys.build(b);
  std::vector<Vec3> x(sys.n), v(sys.n);
  sys.gather(b, x.data(), v.data());
  Q.assign(sys.n, Vec3::Zero());
  V.assign(sys.n, Vec3::Zero());
  inertial_to_democratic(sys.n, sys.m.data(), x.data(), v.data(), Q.data(), V.data());
}

void DemocraticState::inertial(std::vector<Vec3>& x, std::vector<Vec3>& v) const {
  x.resize(sys.n);
  v.resize(sys.n);
  democratic_to_inertial(sys.n, sys.m.data(), Q.data(), V.data(), x.data(), v.data());
}

PointMasses DemocraticState::to_bodies(double G) const {
  std::vector<Vec3> x, v, a(sys.n);
  inertial(x, v);
  direct_accelerations(G, sys.nm, sys.n, sys.m.data(), x.data(), a.data());
  return sys.scatter(x.data(), v.data(), a.data());
}

Vec3 DemocraticState::star_velocity_offset() const {
  Vec3 P = Vec3::Zero();
  for (std::size_t j = 1; j < sys.nm; ++j) P += sys.m[j] * V[j];
  return P / sys.m[0];
}

void kick_far(DemocraticState& s, double h, double G, const std::vector<BodyPair>& close,
              const ExternalForce& external, PointMasses& scratch, std::vector<Vec3>& acc) {
  const std::size_t n = s.sys.n, nm = s.sys.nm;
  if (nm < 2 && !external) return;  // the central body alone: no interaction to kick with
  const double* m = s.sys.m.data();
  // The external force, evaluated on the state before the kick (it may depend on velocities).
  std::vector<Vec3> ae;
  Vec3 acm = Vec3::Zero();
  if (external) {
    std::vector<Vec3> x, v;
    ae.assign(n, Vec3::Zero());
    s.inertial(x, v);
    s.sys.add_external(external, x.data(), v.data(), ae.data(), scratch, acc);
    double M = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      M += m[i];
      acm += m[i] * ae[i];
    }
    acm /= M;
  }
  // Bodies in some flagged pair: only their pairs need the (binary-search) exclusion test.
  std::vector<char> flagged(close.empty() ? 0 : n, 0);
  for (const auto& [i, j] : close) flagged[i] = flagged[j] = 1;
  const auto is_close = [&](std::size_t i, std::size_t j) {
    if (close.empty() || !flagged[i] || !flagged[j]) return false;
    const BodyPair p = i < j ? BodyPair{i, j} : BodyPair{j, i};
    return std::binary_search(close.begin(), close.end(), p);
  };
  // The accelerations depend on Q only, which the kick leaves alone: V is updated in place.
  parallel_for(1, n, [&](std::size_t i) {
    Vec3 ai = Vec3::Zero();
    for (std::size_t j = 1; j < nm; ++j) {
      if (j == i || is_close(i, j)) continue;
      const Vec3 d = s.Q[j] - s.Q[i];
      const double r2 = d.squaredNorm();
      ai += (G * m[j] / (r2 * std::sqrt(r2))) * d;
    }
    s.V[i] += h * ai;
  });
  if (!external) return;
  s.V[0] += h * acm;
  for (std::size_t i = 1; i < n; ++i) s.V[i] += h * (ae[i] - acm);
}

void jump(DemocraticState& s, double h) {
  const Vec3 dx = h * s.star_velocity_offset();
  for (std::size_t i = 1; i < s.sys.n; ++i) s.Q[i] += dx;
}

void kepler_drift_free(DemocraticState& s, double h, double G, const std::vector<char>& skip) {
  const std::size_t n = s.sys.n;
  s.Q[0] += h * s.V[0];
  if (n < 2) return;
  // All bodies at once through the vectorised solver (kepler_batch.hpp), then the flagged ones put
  // back: their drift is IAS15's.
  std::vector<std::pair<std::size_t, std::pair<Vec3, Vec3>>> kept;
  for (std::size_t i = 1; i < n; ++i)
    if (skip[i]) kept.push_back({i, {s.Q[i], s.V[i]}});
  const std::vector<double> mu(n - 1, G * s.sys.m[0]);
  std::atomic<std::size_t> failed{0};  // exceptions may not leave an OpenMP region
  parallel_blocks(n - 1, 256, [&](std::size_t first, std::size_t last) {
    const std::size_t bad = kepler_drift_batch(last - first, mu.data() + first,
                                               s.Q.data() + 1 + first, s.V.data() + 1 + first, h)
                                .failed;
    if (bad) failed += bad;
  });
  for (const auto& [i, qv] : kept) {
    s.Q[i] = qv.first;
    s.V[i] = qv.second;
  }
  if (failed) throw RunError("hybrid drift: a body has an invalid Kepler orbit (r = 0 or NaN)");
}

}  // namespace orbita::nbody::detail
