#include <algorithm>
#include <cmath>

#include "orbita/sph/setups.hpp"

namespace orbita::sph {

void finish_particles(GasState& g, int dim, double eta, const std::vector<double>& rho) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.id[i] = i;
    g.h[i] = eta * std::pow(g.m[i] / rho[i], 1.0 / dim);
    g.rho[i] = rho[i];
    g.omega[i] = 1.0;
    g.ax[i] = g.ay[i] = g.az[i] = 0.0;
  }
}

InitialConditions uniform_setup(const UniformParams& p, const SphOptions& o) {
  InitialConditions ic;
  ic.dim = p.dim;
  ic.box = p.box;
  // A glass is relaxed with the run's own kernel and eta, so that it is uniform for that kernel.
  GlassParams gp;
  gp.kernel = o.kernel;
  gp.eta = o.eta;
  const LatticePoints pts =
      p.lattice == LatticeType::glass
          ? make_glass(p.dim, p.box.lo, p.box.hi,
                       static_cast<std::size_t>(std::max(2.0, std::round(p.n_particles))), gp)
          : make_lattice(p.lattice, p.dim, p.box.lo, p.box.hi, p.n_particles);
  double V = 1;
  for (int a = 0; a < p.dim; ++a) V *= p.box.length(a);
  GasState& g = ic.gas;
  g.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    g.x[i] = pts.x[i];
    g.y[i] = pts.y[i];
    g.z[i] = pts.z[i];
    g.m[i] = p.rho * V / static_cast<double>(pts.size());
    g.u[i] = p.u;
  }
  finish_particles(g, p.dim, o.eta, std::vector<double>(pts.size(), p.rho));
  return ic;
}

}  // namespace orbita::sph
