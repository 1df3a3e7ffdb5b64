// Evrard (1988) collapse initial conditions.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "orbita/sph/gravity_setups.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

InitialConditions evrard_setup(const EvrardParams& p, const SphOptions& o) {
  // rho = M / (2 pi R^2 r): exactly round(n) equal masses M/n on a uniform arrangement (a glass
  // relaxed with the run's kernel and eta by default, or a lattice) stretched radially so that
  // the k-th point by distance encloses the mass fraction (k + 1/2)/n, r = R q^(1/2)
  // (power_law_sphere with slope 1). A lattice keeps its planes: its cut surface is faceted
  // and the collapse turns it into a rounded cube; the glass is isotropic.
  const double R = p.radius;
  SphereParams sp;
  sp.radius = R;
  sp.n = p.n_particles;
  sp.lattice = p.lattice;
  sp.glass.kernel = o.kernel;
  sp.glass.eta = o.eta;
  const LatticePoints pts = power_law_sphere(sp, 1.0);
  InitialConditions ic;
  ic.dim = 3;
  ic.box = Box{{-100 * R, -100 * R, -100 * R}, {100 * R, 100 * R, 100 * R}, {false, false, false}};
  GasState& g = ic.gas;
  g.resize(pts.size());
  std::vector<double> rho(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    g.x[k] = pts.x[k];
    g.y[k] = pts.y[k];
    g.z[k] = pts.z[k];
    g.m[k] = p.mass / static_cast<double>(pts.size());
    g.u[k] = p.u0 * p.mass / R;  // G = 1
    const double r = std::max(
        std::sqrt(pts.x[k] * pts.x[k] + pts.y[k] * pts.y[k] + pts.z[k] * pts.z[k]), 1e-3 * R);
    rho[k] = p.mass / (2.0 * std::numbers::pi * R * R * r);  // first guess of h only
  }
  finish_particles(g, 3, o.eta, rho);
  return ic;
}

}  // namespace orbita::sph
