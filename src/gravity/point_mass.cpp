// Gas <-> point-mass gravity by softened direct summation. Each pair (gas i, point k) is evaluated
// once and applied to both sides with opposite signs, so sum m a over the pair vanishes exactly.
// Pair softening length: h_ik = max(h_i, eps_k) (see gravity.hpp).
// A gas target mask (GasOutput::active) limits the gas side only: the points always feel every
// gas particle (they live on the smallest time step), so with a mask the pairwise cancellation
// holds per step of each gas particle, not per call.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dispatch.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::gravity {

double point_mass_gas_forces(const GasView& gas, const PointView& points, const TreeOptions& opts,
                             const GasOutput& gas_out, const PointOutput& point_out) {
  opts.validate();
  gas.validate("point-gas gravity: gas");
  points.validate("point-gas gravity: points");
  gas_out.validate("point-gas gravity: gas output");
  if (gas.n == 0 || points.n == 0) return 0.0;
  const double G = opts.G;
  const std::size_t np = points.n;
  const auto ng = static_cast<std::ptrdiff_t>(gas.n);
  // Per-point sums (acceleration x, y, z and potential) and the energy, one slot per thread,
  // combined in thread order afterwards so the result does not depend on thread timing.
  // A few thousand pairs (one sink, every substep) are not worth a parallel region.
  const bool parallel = gas.n * np > 50000;
  const int nt = parallel ? omp_get_max_threads() : 1;
  std::vector<double> slots(static_cast<std::size_t>(nt) * (4 * np + 1), 0.0);
  detail::with_softening(opts, [&](const auto& soft) {
#pragma omp parallel if (parallel) num_threads(nt)
    {
      double* mine = &slots[static_cast<std::size_t>(omp_get_thread_num()) * (4 * np + 1)];
      double e = 0.0;
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < ng; ++i) {
        double ax = 0, ay = 0, az = 0, phi = 0;
        for (std::size_t k = 0; k < np; ++k) {
          const Vec3& p = points.pos[k];
          const double dx = gas.x[i] - p.x(), dy = gas.y[i] - p.y(), dz = gas.z[i] - p.z();
          const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double hk = std::max(gas.h[i], points.eps ? points.eps[k] : 0.0);
          double pot, dpdr, dwdr;
          if (r > 0) {
            softened(soft, r, hk, Want{true, false}, pot, dpdr, dwdr);
          } else {
            // Coincident: no force; the kernel's central potential, none if unsoftened.
            pot = hk > 0 ? soft.phi0(hk) : 0.0, dpdr = 0;
          }
          // a_i = -G m_k phi'(r) rhat_ki,  a_k = +G m_i phi'(r) rhat_ki.
          const double f = r > 0 ? dpdr / r : 0.0;
          ax -= points.m[k] * f * dx, ay -= points.m[k] * f * dy, az -= points.m[k] * f * dz;
          phi += points.m[k] * pot;
          mine[4 * k + 0] += gas.m[i] * f * dx;
          mine[4 * k + 1] += gas.m[i] * f * dy;
          mine[4 * k + 2] += gas.m[i] * f * dz;
          mine[4 * k + 3] += gas.m[i] * pot;
          e += gas.m[i] * points.m[k] * pot;
        }
        if (!gas_out.wants(static_cast<std::size_t>(i))) continue;
        gas_out.ax[i] += G * ax, gas_out.ay[i] += G * ay, gas_out.az[i] += G * az;
        if (gas_out.phi) gas_out.phi[i] += G * phi;
      }
      mine[4 * np] = e;
    }
  });
  std::vector<double> point_sum(4 * np, 0.0);
  double energy = 0.0;
  for (int t = 0; t < nt; ++t) {
    const double* part = &slots[static_cast<std::size_t>(t) * (4 * np + 1)];
    for (std::size_t j = 0; j < 4 * np; ++j) point_sum[j] += part[j];
    energy += part[4 * np];
  }
  for (std::size_t k = 0; k < np; ++k) {
    if (point_out.acc)
      point_out.acc[k] += G * Vec3(point_sum[4 * k], point_sum[4 * k + 1], point_sum[4 * k + 2]);
    if (point_out.phi) point_out.phi[k] += G * point_sum[4 * k + 3];
  }
  return G * energy;
}

}  // namespace orbita::gravity
