#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

// 3D Sod tube: two lattices of the same type, one per half of [-1, 1) x [0, W) x [0, W), with
// particle numbers in the ratio rho_l / rho_r so that the masses are (nearly) equal; each half's
// mass is m = rho V / N exactly, so the lattice rounding changes m, never the density. With
// rho_l / rho_r = 8 and a close-packed lattice the left cell is half the right one and the
// masses are equal when W holds an even number of left cells (true for the defaults).
InitialConditions sod_tube_setup(const SodParams& p, const SphOptions& o) {
  if (o.eos.type != EosType::adiabatic) throw InputError("sod setup needs an adiabatic EOS");
  if (!(p.width > 0)) throw InputError("sod setup: width must be positive");
  InitialConditions ic;
  ic.dim = 3;
  ic.box = Box{{-1, 0, 0}, {1, p.width, p.width}, {true, true, true}};
  const double ratio = p.rho_left / p.rho_right;
  const double n_r = p.n_particles / (1.0 + ratio), n_l = p.n_particles - n_r;
  const LatticePoints L = make_lattice(p.lattice, 3, {-1, 0, 0}, {0, p.width, p.width}, n_l);
  const LatticePoints R = make_lattice(p.lattice, 3, {0, 0, 0}, {1, p.width, p.width}, n_r);
  const double V = p.width * p.width;  // volume of each half (length 1)
  GasState& g = ic.gas;
  g.resize(L.size() + R.size());
  std::vector<double> rho(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const bool left = i < L.size();
    const LatticePoints& S = left ? L : R;
    const std::size_t k = left ? i : i - L.size();
    g.x[i] = S.x[k];
    g.y[i] = S.y[k];
    g.z[i] = S.z[k];
    rho[i] = left ? p.rho_left : p.rho_right;
    g.m[i] = rho[i] * V / static_cast<double>(S.size());
    g.u[i] = (left ? p.P_left : p.P_right) / (rho[i] * (o.eos.gamma - 1.0));
  }
  finish_particles(g, 3, o.eta, rho);
  return ic;
}

}  // namespace orbita::sph
