// The Wisdom-Holman operators.
//
// Kick (the lecture's impulsive interaction step): Delta v'_i = h (dv'_i/dt)_interaction with
//   (dv'_i/dt)_int = -(1/m'_i) dH_int/dr'_i.
// Jacobi: H_int = H - H_Kepler = Phi(r) + sum_i G m_i eta_{i-1} / r'_i, where Phi is the full
// potential. The Jacobi map is linear, so -(1/m'_i) dPhi/dr'_i is the Jacobi transform of the
// inertial accelerations a_k (Rein & Tamayo 2015, eq. 11), and the Kepler term adds +mu_i
// r'_i/r'^3:
//   a'_i,int = J(a)_i + mu_i r'_i / r'_i^3.
// Democratic heliocentric: H_int = -sum_{0<i<j} G m_i m_j / |Q_i - Q_j|, so the kick is the mutual
// attraction of the non-central bodies only.
// Drift: every canonical body moves on its Kepler orbit about mu_i (f and g functions, exact); the
// centre of mass moves uniformly.
// Jump (democratic heliocentric): Q_i += h sum_j P_j / m_0 (from H_jump = |sum P|^2 / 2 m_0).
#include <atomic>
#include <cmath>

#include "common/parallel.hpp"
#include "kepler/kepler_batch.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/nbody/coordinates.hpp"
#include "orbita/nbody/gravity.hpp"
#include "orbita/nbody/kepler.hpp"
#include "wisdom_holman.hpp"

namespace orbita::nbody::detail {

void WisdomHolman::interaction(const Vec3* x, const Vec3* v) const {
  const std::size_t n = sys_.n, nm = sys_.nm;
  const double* m = sys_.m.data();
  acc_[0].setZero();  // internal forces do not move the centre of mass
  if (opts_.coordinates == Coordinates::jacobi && !external_ && n - nm >= kParallelThreshold) {
    jacobi_test_particles_interaction(x);
    return;
  }
  if (opts_.coordinates == Coordinates::jacobi) {
    jacobi_to_inertial(n, m, x, xi_.data());
    direct_accelerations(opts_.G, nm, n, m, xi_.data(), ai_.data());
    if (external_) {
      jacobi_to_inertial(n, m, v, vi_.data());
      sys_.add_external(external_, xi_.data(), vi_.data(), ai_.data(), ext_bodies_, ext_acc_);
    }
    inertial_to_jacobi(n, m, ai_.data(), aj_.data());
    if (external_) acc_[0] = aj_[0];
    parallel_for(1, n, [&](std::size_t i) {
      const double r2 = x[i].squaredNorm();
      const double k = mu_[i] / (r2 * std::sqrt(r2));
      acc_[i] = aj_[i] + k * x[i];
    });
    return;
  }
  // Democratic heliocentric: planets and test particles attract each other, the star is absent.
  direct_accelerations(opts_.G, nm - 1, n - 1, m + 1, x + 1, ai_.data() + 1);
  if (external_) {
    democratic_to_inertial(n, m, x, v, xi_.data(), vi_.data());
    aj_.assign(n, Vec3::Zero());
    sys_.add_external(external_, xi_.data(), vi_.data(), aj_.data(), ext_bodies_, ext_acc_);
    double M = 0.0;
    Vec3 acm = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      M += m[i];
      acm += m[i] * aj_[i];
    }
    // V_i are velocities relative to the centre of mass: an external a_i changes them by
    // a_i - a_cm, and the centre of mass (V_0) by a_cm.
    acc_[0] = acm / M;
    for (std::size_t i = 1; i < n; ++i) ai_[i] += aj_[i] - acc_[0];
  }
  parallel_for(1, n, [&](std::size_t i) { acc_[i] = ai_[i]; });
}

// The same Jacobi interaction with many test particles: the massive bodies as above, then each
// test particle's whole chain in one threaded loop (one parallel region instead of four):
//   x_k = x'_k + R (R = x'_0, the centre of mass), a_k = sum_j G m_j (x_j - x_k) / |x_j - x_k|^3,
//   a'_k = a_k - A (A = sum_j m_j a_j / M, the Jacobi map of the accelerations), and the Kepler
//   term mu_k x'_k / |x'_k|^3.
void WisdomHolman::massive_jacobi_interaction(const Vec3* x) const {
  const std::size_t nm = sys_.nm;
  const double* m = sys_.m.data();
  jacobi_to_inertial(nm, m, x, xi_.data());
  direct_accelerations(opts_.G, nm, nm, m, xi_.data(), ai_.data());
  inertial_to_jacobi(nm, m, ai_.data(), aj_.data());
  for (std::size_t i = 1; i < nm; ++i) {
    const double r2 = x[i].squaredNorm();
    acc_[i] = aj_[i] + (mu_[i] / (r2 * std::sqrt(r2))) * x[i];
  }
}

void WisdomHolman::jacobi_test_particles_interaction(const Vec3* x) const {
  massive_jacobi_interaction(x);
  const Vec3 R = x[0];
  parallel_for(sys_.nm, sys_.n, [&](std::size_t k) {
    const Vec3 xk = x[k] + R;
    const Vec3 a = attraction_of_massive(xk);
    xi_[k] = xk;
    ai_[k] = a;
    acc_[k] = test_particle_jacobi_acceleration(a, x[k], k);
  });
}

void WisdomHolman::apply_kick(double h, Vec3* v) const {
  parallel_for(0, sys_.n, [&](std::size_t i) { v[i] += h * acc_[i]; });
}

// Modified kick (Wisdom, Holman & Touma 1996, sec. 5). The map's error Hamiltonian (L_H f =
// {f, H}; A = H_Kepler, B = H_int = B(q)) is
//   DKD: (h^2/12) {{A,B},B} - (h^2/24) {{B,A},A},   KDK: -(h^2/24) {{A,B},B} + (h^2/12) {{B,A},A}.
// The {{B,A},A} term is O(eps) and a coboundary of A: the corrector removes it, and in doing so
// turns the O(eps^2) part into (h^2/24) {{A,B},B} for both splittings (they are conjugate), the
// term that shifts the mean motions. With {{A,B},B} = sum_j |grad_j B|^2 / m'_j, kicking with
//   B~ = B - (h^2/24) sum_j |grad_j B|^2 / m'_j
// cancels it. Its force per unit mass is a_k + (h^2/12) sum_j (d a_k / d q_j) a_j (the Hessian
// of B is symmetric) = a_k(q + (h^2/12) a(q)) + O(eps^3 h^4): the ordinary accelerations at
// positions displaced along the accelerations themselves, two force evaluations and no gradient.
void WisdomHolman::kernel_interaction(const Vec3* x, const Vec3* v) const {
  interaction(x, v);
  if (opts_.kernel != Kernel::modified_kick) return;
  const double shift = dt_ * dt_ / 12.0;
  xt_[0] = x[0];
  parallel_for(1, sys_.n, [&](std::size_t i) { xt_[i] = x[i] + shift * acc_[i]; });
  interaction(xt_.data(), v);
}

void WisdomHolman::kick(double h, const Vec3* x, Vec3* v) const {
  interaction(x, v);
  apply_kick(h, v);
}

void WisdomHolman::drift(double h, Vec3* x, Vec3* v) const {
  x[0] += h * v[0];
  // All bodies at once, vectorised across bodies (kepler_batch.hpp); blocks of 256 per thread.
  std::atomic<std::size_t> failed{0};  // exceptions may not leave an OpenMP region
  parallel_blocks(sys_.n - 1, 256, [&](std::size_t first, std::size_t last) {
    const std::size_t bad =
        kepler_drift_batch(last - first, mu_.data() + 1 + first, x + 1 + first, v + 1 + first, h)
            .failed;
    if (bad) failed += bad;
  });
  if (failed)
    throw RunError("Wisdom-Holman drift: a body has an invalid Kepler orbit (r = 0 or NaN)");
}

void WisdomHolman::jump(double h, Vec3* x, const Vec3* v) const {
  const std::size_t n = sys_.n, nm = sys_.nm;
  Vec3 P = Vec3::Zero();
  for (std::size_t i = 1; i < nm; ++i) P += sys_.m[i] * v[i];
  const Vec3 dx = (h / sys_.m[0]) * P;
  for (std::size_t i = 1; i < n; ++i) x[i] += dx;
}

}  // namespace orbita::nbody::detail
