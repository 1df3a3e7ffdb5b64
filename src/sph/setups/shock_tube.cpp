#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

InitialConditions sod_setup(const SodParams& p, const SphOptions& o) {
  if (p.dim == 3) return sod_tube_setup(p, o);
  if (p.dim != 1) throw InputError("sod setup: dim must be 1 or 3");
  if (o.eos.type != EosType::adiabatic) throw InputError("sod setup needs an adiabatic EOS");
  InitialConditions ic;
  ic.dim = 1;
  ic.box = Box{{-1, 0, 0}, {1, 0, 0}, {true, false, false}};
  // Equal masses: spacing ratio rho_l/rho_r; n_l + n_r = n with n_l/n_r = rho_l/rho_r.
  const double ratio = p.rho_left / p.rho_right;
  const auto nr =
      static_cast<std::size_t>(std::max(1.0, std::round(p.n_particles / (1.0 + ratio))));
  const auto nl = static_cast<std::size_t>(std::round(nr * ratio));
  const double m = p.rho_left / static_cast<double>(nl);
  GasState& g = ic.gas;
  g.resize(nl + nr);
  std::vector<double> rho(nl + nr);
  for (std::size_t i = 0; i < nl + nr; ++i) {
    const bool left = i < nl;
    g.x[i] = left ? -1.0 + (i + 0.5) / nl : (i - nl + 0.5) / nr;
    g.m[i] = left ? m : p.rho_right / static_cast<double>(nr);
    rho[i] = left ? p.rho_left : p.rho_right;
    g.u[i] = (left ? p.P_left / p.rho_left : p.P_right / p.rho_right) / (o.eos.gamma - 1.0);
  }
  finish_particles(g, 1, o.eta, rho);
  return ic;
}

}  // namespace orbita::sph
