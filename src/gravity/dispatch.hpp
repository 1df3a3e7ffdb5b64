#pragma once
// Runtime choice of softening -> compile-time policy, so inner loops are specialised per kernel.
#include "orbita/gravity/kernel_softening.hpp"
#include "orbita/gravity/options.hpp"
#include "orbita/gravity/softening.hpp"

namespace orbita::gravity::detail {

template <class F>
decltype(auto) with_softening(const TreeOptions& o, F&& f) {
  if (o.softening == Softening::newtonian) return f(NewtonianSoftening{});
  return kernels::with_kernel(o.kernel, [&](auto k) { return f(KernelSoftening<decltype(k)>{}); });
}

}  // namespace orbita::gravity::detail
