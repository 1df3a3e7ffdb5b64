#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

InitialConditions sedov_setup(const SedovParams& p, const SphOptions& o) {
  if (o.eos.type != EosType::adiabatic) throw InputError("sedov setup needs an adiabatic EOS");
  UniformParams up;
  up.dim = 3;
  up.n_particles = p.n_particles;
  up.rho = p.rho;
  up.u = p.pressure / ((o.eos.gamma - 1.0) * p.rho);
  up.lattice = p.lattice;
  InitialConditions ic = uniform_setup(up, o);
  GasState& g = ic.gas;
  // Blast energy spread with the kernel weight W(r, h0) over the particles within its support,
  // h0 = the lattice smoothing length (so the injection region is resolved by ~60 particles).
  const double h0 = g.h[0];
  std::vector<double> w(g.size(), 0.0);
  double wsum = 0;
  kernels::with_kernel(o.kernel, [&](auto k) {
    using K = decltype(k);
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double r = std::sqrt(g.x[i] * g.x[i] + g.y[i] * g.y[i] + g.z[i] * g.z[i]);
      w[i] = g.m[i] * kernels::Kernel<K, 3>::W(r, h0);
      wsum += w[i];
    }
  });
  if (!(wsum > 0)) throw InputError("sedov setup: no particle inside the injection kernel");
  for (std::size_t i = 0; i < g.size(); ++i) g.u[i] += p.energy * w[i] / (wsum * g.m[i]);
  return ic;
}

}  // namespace orbita::sph
