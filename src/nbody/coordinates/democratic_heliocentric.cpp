// Democratic heliocentric coordinates (Duncan, Levison & Lee 1998, AJ 116, 2067, sec. 3): positions
// relative to the star, momenta barycentric. The star's own position and momentum are replaced by
// the centre of mass, which moves uniformly. The Hamiltonian splits as
//   H = H_Kepler + H_interaction + H_jump,
//   H_Kepler = sum_i [P_i^2 / (2 m_i) - G m_0 m_i / Q_i],
//   H_interaction = - sum_{0<i<j} G m_i m_j / |Q_i - Q_j|,
//   H_jump = |sum_i P_i|^2 / (2 m_0)   (the star's kinetic energy: the "jump" drift of every Q_i).
#include "common/parallel.hpp"
#include "orbita/nbody/coordinates.hpp"

namespace orbita::nbody {

void inertial_to_democratic(std::size_t n, const double* m, const Vec3* x, const Vec3* v, Vec3* Q,
                            Vec3* V) {
  double M = 0.0;
  Vec3 xc = Vec3::Zero(), vc = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    M += m[i];
    xc += m[i] * x[i];
    vc += m[i] * v[i];
  }
  xc /= M;
  vc /= M;
  const Vec3 x0 = x[0];
  detail::parallel_for(1, n, [&](std::size_t i) {
    Q[i] = x[i] - x0;
    V[i] = v[i] - vc;
  });
  Q[0] = xc;
  V[0] = vc;
}

void democratic_to_inertial(std::size_t n, const double* m, const Vec3* Q, const Vec3* V, Vec3* x,
                            Vec3* v) {
  // sum m_i x_i = M X_cm with x_i = Q_i + x_0  =>  x_0 = X_cm - sum_{i>0} m_i Q_i / M;
  // sum m_i v_i = M V_cm with v_i = V_i + V_cm =>  v_0 = V_cm - sum_{i>0} m_i V_i / m_0.
  double M = m[0];
  Vec3 sq = Vec3::Zero(), sp = Vec3::Zero();
  for (std::size_t i = 1; i < n; ++i) {
    M += m[i];
    sq += m[i] * Q[i];
    sp += m[i] * V[i];
  }
  const Vec3 x0 = Q[0] - sq / M;
  const Vec3 vc = V[0];
  detail::parallel_for(1, n, [&](std::size_t i) {
    x[i] = Q[i] + x0;
    v[i] = V[i] + vc;
  });
  x[0] = x0;
  v[0] = vc - sp / m[0];
}

}  // namespace orbita::nbody
