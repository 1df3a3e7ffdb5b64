// Direct summation: every target against every source with the same pair terms as the tree's
// particle-particle part (interact.hpp), OpenMP threaded over targets. O(N_t N_s); the reference.
#include <algorithm>

#include "dispatch.hpp"
#include "interact.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::gravity {

void direct_accelerations(const GasView& sources, const GasView& targets,
                          const TreeOptions& opts, const GasOutput& out) {
  opts.validate();
  sources.validate("direct gravity sources");
  targets.validate("direct gravity targets");
  out.validate("direct gravity output");
  detail::SourceList all;
  all.append(sources.x, sources.y, sources.z, sources.m, sources.h, sources.zeta, 0, sources.n);
  // One pseudo-leaf holding every source (its box and largest h), for kernel_pairs.
  detail::NearLeaves one;
  {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, hmax = 0;
    for (std::size_t j = 0; j < sources.n; ++j) {
      const double p[3] = {sources.x[j], sources.y[j], sources.z[j]};
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
      hmax = std::max(hmax, sources.h[j]);
    }
    one.append(0, static_cast<std::uint32_t>(sources.n), lo, hi, hmax);
  }
  const bool grad_h = opts.grad_h && sources.zeta != nullptr && targets.zeta != nullptr;
  const Want want{out.phi != nullptr, grad_h};
  detail::with_softening(opts, [&](const auto& soft) {
    const auto n = static_cast<std::ptrdiff_t>(targets.n);
#pragma omp parallel
    {
    detail::Scratch scratch;
#pragma omp for schedule(dynamic, 16)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const detail::Target t{targets.x[i], targets.y[i], targets.z[i], targets.h[i],
                             grad_h ? targets.zeta[i] : 0.0};
      detail::Accum acc;
      detail::newton_pairs(all, t, soft.support, acc);
      if (soft.support > 0) detail::kernel_pairs(soft, all, one, t, want, scratch, acc);
      out.ax[i] = opts.G * acc.ax, out.ay[i] = opts.G * acc.ay, out.az[i] = opts.G * acc.az;
      if (out.phi) out.phi[i] = opts.G * acc.phi;
    }
    }
  });
}

void direct_accelerations(const GasView& gas, const TreeOptions& opts, std::vector<double>& ax,
                          std::vector<double>& ay, std::vector<double>& az,
                          std::vector<double>* phi) {
  direct_accelerations(gas, gas, opts, GasOutput::of(gas.n, ax, ay, az, phi));
}

}  // namespace orbita::gravity
