#pragma once
// Softening by the SPH kernel itself (Price & Monaghan 2007, MNRAS 374, 1347, eqs. 10-14): a gas
// particle is the mass distribution m W(r, h), whose potential per unit G m is
//   phi(r, h) = -phi_K(r/h) / h,   dphi/dr = g_K(r/h) / h^2,   g_K = M(q)/q^2,
// with M(q) the kernel mass enclosed within q. For r >= R h (R = kernel radius) M = 1 and the
// potential is exactly -1/r. The shapes phi_K, g_K come from orbita/kernels (SoftenedGravity<K>).
#include <memory>

#include "orbita/gravity/kernel_table.hpp"
#include "orbita/gravity/softening.hpp"
#include "orbita/kernels/kernels.hpp"

namespace orbita::gravity {

// The exact shapes (inner) serve the point-mass forces and the grad-h term; the tree and direct
// summation evaluate the close pairs from `table` (kernel_table.hpp, interpolation error < 1e-12).
template <class K>
struct KernelSoftening {
  double support = K::radius;
  std::shared_ptr<const KernelTable> table =
      std::make_shared<const KernelTable>(KernelTable::make<K>());
  double dwdr(double r, double h) const { return kernels::Kernel<K, 3>::dWdr(r, h); }
  double phi0(double h) const { return -K::grav_potential(0.0) / h; }
  void inner(double r, double h, Want w, double& phi, double& dphidr, double& dwdr) const {
    const double hinv = 1.0 / h;
    const double q = r * hinv;
    phi = w.phi ? -K::grav_potential(q) * hinv : 0.0;
    dphidr = K::grav_force(q) * hinv * hinv;
    dwdr = w.dw ? kernels::Kernel<K, 3>::dWdr(r, h) : 0.0;
  }
};

}  // namespace orbita::gravity
