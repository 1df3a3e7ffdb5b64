// Direct summation: every target against every source with the same pair terms as the tree's
// particle-particle part (interact.hpp), OpenMP threaded over targets. O(N_t N_s); the reference.
// Targets not selected by out.active are skipped.
#include <algorithm>

#include "dispatch.hpp"
#include "interact.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::gravity {

void direct_accelerations(const GasView& sources, const GasView& targets, const TreeOptions& opts,
                          const GasOutput& out) {
  opts.validate();
  sources.validate("direct gravity sources");
  targets.validate("direct gravity targets");
  out.validate("direct gravity output");
  detail::SourceList all;
  all.append(sources.x, sources.y, sources.z, sources.m, sources.h, sources.zeta, 0, sources.n);
  const bool grad_h = opts.grad_h && sources.zeta != nullptr && targets.zeta != nullptr;
  const Want want{out.phi != nullptr, grad_h};
  detail::with_softening(opts, [&](const auto& soft) {
    const auto n = static_cast<std::ptrdiff_t>(targets.n);
    std::size_t work = targets.n;
    if (out.active)
      work = static_cast<std::size_t>(
          std::count_if(out.active, out.active + targets.n, [](std::uint8_t a) { return a != 0; }));
#pragma omp parallel if (work > 64)
    {
      detail::Scratch scratch;
#pragma omp for schedule(dynamic, 16)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (!out.wants(static_cast<std::size_t>(i))) continue;
        const detail::Target t{targets.x[i], targets.y[i], targets.z[i], targets.h[i],
                               grad_h ? targets.zeta[i] : 0.0};
        detail::Accum acc;
        if (soft.support > 0) {
          scratch.fit(all.n);
          detail::newton_pairs(all, t, soft.support, acc, scratch.flag.data());
          detail::kernel_pairs(soft, all, t, want, scratch, acc);
        } else {
          detail::newton_pairs(all, t, soft.support, acc);
        }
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
