#pragma once
// SPH smoothing kernels (stateless structs) and the runtime dispatch on KernelKind.
//
// Every shape K provides: name, kind, radius (support in units of h), sigma[d-1] (normalisation
// in d = 1, 2, 3), f(q), df(q), df_over_q(q), and the 3D softened-gravity shapes
// grav_potential(q), grav_force(q), grav_force_over_q(q), grav_dphidh(q)
// (see kernels/piecewise.hpp for their definitions). Kernel<K, Dim> gives W, dW/dr, gradW, dW/dh;
// SoftenedGravity<K> gives the softened potential and force.
//
//   with_kernel(KernelKind::cubic, [&](auto k) { using K = decltype(k); ... Kernel<K, 3>::W(r, h);
//   });
#include <utility>

#include "orbita/kernels/bsplines.hpp"
#include "orbita/kernels/gaussian.hpp"
#include "orbita/kernels/kernel.hpp"
#include "orbita/kernels/kind.hpp"
#include "orbita/kernels/wendland.hpp"

namespace orbita::kernels {

// Calls f(K{}) with the kernel shape struct named by `kind`; all branches must return one type.
template <class F>
decltype(auto) with_kernel(KernelKind kind, F&& f) {
  switch (kind) {
    case KernelKind::cubic:
      return std::forward<F>(f)(CubicKernel{});
    case KernelKind::gaussian:
      return std::forward<F>(f)(GaussianKernel{});
    case KernelKind::quartic:
      return std::forward<F>(f)(QuarticKernel{});
    case KernelKind::quintic:
      return std::forward<F>(f)(QuinticKernel{});
    case KernelKind::wendland_c2:
      return std::forward<F>(f)(WendlandC2Kernel{});
    case KernelKind::wendland_c4:
      return std::forward<F>(f)(WendlandC4Kernel{});
    case KernelKind::wendland_c6:
      break;
  }
  return std::forward<F>(f)(WendlandC6Kernel{});
}

}  // namespace orbita::kernels
