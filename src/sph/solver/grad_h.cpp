// grad-h factor zeta/Omega by a neighbour search (equations in grad_h.hpp).
#include "orbita/sph/grad_h.hpp"

#include <algorithm>

#include "orbita/kernels/kernels.hpp"
#include "orbita/sph/tree.hpp"

namespace orbita::sph {

void grad_h_zeta(const GasState& g, kernels::KernelKind kernel, std::vector<double>& zo,
                 const std::uint8_t* active) {
  const std::size_t n = g.size();
  if (!active || zo.size() != n) zo.assign(n, 0.0);
  if (n == 0) return;
  NeighbourTree tree;
  const double big = 1e300;
  const Box open{{-big, -big, -big}, {big, big, big}, {false, false, false}};
  tree.build(g.x.data(), g.y.data(), g.z.data(), n, open);
  kernels::with_kernel(kernel, [&](auto k) {
    using K = decltype(k);
    using SG = kernels::SoftenedGravity<K>;
    const auto& leaves = tree.leaves();
    const auto& order = tree.order();
    // A substep with few active particles is not worth a parallel region.
    std::size_t work = n;
    if (active) work = static_cast<std::size_t>(std::count(active, active + n, std::uint8_t{1}));
#pragma omp parallel if (work > 256)
    {
      Candidates c;
#pragma omp for schedule(dynamic, 8)
      for (std::size_t l = 0; l < leaves.size(); ++l) {
        const auto& node = tree.node(leaves[l]);
        double hmax = 0;
        bool any = false;
        for (std::uint32_t s = node.start; s < node.start + node.count; ++s) {
          const std::uint32_t i = order[s];
          if (active && !active[i]) continue;
          hmax = std::max(hmax, g.h[i]), any = true;
        }
        if (!any) continue;
        c.clear();
        tree.gather(l, K::radius * hmax, 0.0, c);
        for (std::uint32_t s = node.start; s < node.start + node.count; ++s) {
          const std::uint32_t i = order[s];
          if (active && !active[i]) continue;
          const double hi = g.h[i], r2max = K::radius * K::radius * hi * hi;
          double sum = 0;
          for (std::size_t a = 0; a < c.size(); ++a) {
            const double dx = c.x[a] - g.x[i], dy = c.y[a] - g.y[i], dz = c.z[a] - g.z[i];
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < r2max) sum += g.m[c.j[a]] * SG::dphidh(std::sqrt(r2), hi);
          }
          zo[i] = hi / (3.0 * g.rho[i]) * sum / g.omega[i];
        }
      }
    }
  });
}

}  // namespace orbita::sph
