// Direct-summation Newtonian accelerations, pairwise symmetric for the massive bodies (Newton's
// third law applied exactly, so momentum is conserved to round-off).
#include <cmath>

#include "common/parallel.hpp"
#include "orbita/nbody/gravity.hpp"

namespace orbita::nbody {

void direct_accelerations(double G, std::size_t nm, std::size_t n, const double* m, const Vec3* x,
                          Vec3* a) {
  for (std::size_t i = 0; i < nm; ++i) a[i].setZero();
  for (std::size_t i = 0; i < nm; ++i) {
    for (std::size_t j = i + 1; j < nm; ++j) {
      const Vec3 d = x[j] - x[i];
      const double r2 = d.squaredNorm();
      const double inv_r3 = G / (r2 * std::sqrt(r2));
      a[i] += (m[j] * inv_r3) * d;
      a[j] -= (m[i] * inv_r3) * d;
    }
  }
  detail::parallel_for(nm, n, [&](std::size_t k) {
    Vec3 acc = Vec3::Zero();
    for (std::size_t j = 0; j < nm; ++j) {
      const Vec3 d = x[j] - x[k];
      const double r2 = d.squaredNorm();
      acc += (G * m[j] / (r2 * std::sqrt(r2))) * d;
    }
    a[k] = acc;
  });
}

}  // namespace orbita::nbody
