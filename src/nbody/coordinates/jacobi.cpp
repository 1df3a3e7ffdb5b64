// Jacobi coordinates (Wisdom & Holman 1991, sec. 3): each body is referred to the centre of mass of
// the bodies before it. With R_i the centre of mass of bodies 0..i and eta_i their mass,
//   x'_i = x_i - R_{i-1},   R_i = R_{i-1} + (m_i / eta_i) x'_i,   x'_0 = R_{n-1}.
// Massless bodies do not move R, so test particles after the massive ones are independent (and
// the loops over them are parallel).
#include "common/parallel.hpp"
#include "orbita/nbody/coordinates.hpp"

namespace orbita::nbody {

void inertial_to_jacobi(std::size_t n, const double* m, const Vec3* x, Vec3* xj) {
  Vec3 s = m[0] * x[0];  // sum_{j<i} m_j x_j
  double eta = m[0];
  std::size_t i = 1;
  for (; i < n && m[i] > 0.0; ++i) {
    xj[i] = x[i] - s / eta;
    s += m[i] * x[i];
    eta += m[i];
  }
  const Vec3 com = s / eta;
  const std::size_t first_test = i;
  detail::parallel_for(first_test, n, [&](std::size_t k) { xj[k] = x[k] - com; });
  xj[0] = com;
}

void jacobi_to_inertial(std::size_t n, const double* m, const Vec3* xj, Vec3* x) {
  std::size_t nm = 1;
  double eta = m[0];
  while (nm < n && m[nm] > 0.0) eta += m[nm++];
  const Vec3 com = xj[0];
  detail::parallel_for(nm, n, [&](std::size_t k) { x[k] = xj[k] + com; });
  // Walk back from R_{nm-1} = com: R_{i-1} = R_i - (m_i / eta_i) x'_i, x_i = x'_i + R_{i-1}.
  Vec3 R = com;
  for (std::size_t i = nm - 1; i >= 1; --i) {
    R -= (m[i] / eta) * xj[i];
    x[i] = xj[i] + R;
    eta -= m[i];
  }
  x[0] = R;
}

}  // namespace orbita::nbody
