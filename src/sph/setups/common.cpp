#include <algorithm>
#include <cmath>
#include <utility>

#include "orbita/sph/setups.hpp"

namespace orbita::sph {

namespace {

// finish_particles with particle i's density rho(i).
template <class Rho>
void finish_with(GasState& g, int dim, double eta, Rho&& rho) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.id[i] = i;
    g.h[i] = eta * std::pow(g.m[i] / rho(i), 1.0 / dim);
    g.rho[i] = rho(i);
    g.omega[i] = 1.0;
    g.ax[i] = g.ay[i] = g.az[i] = 0.0;
  }
}

}  // namespace

void finish_particles(GasState& g, int dim, double eta, const std::vector<double>& rho) {
  finish_with(g, dim, eta, [&rho](std::size_t i) { return rho[i]; });
}

InitialConditions uniform_setup(const UniformParams& p, const SphOptions& o) {
  InitialConditions ic;
  ic.dim = p.dim;
  ic.box = p.box;
  // A glass is relaxed with the run's own kernel and eta, so that it is uniform for that kernel.
  GlassParams gp;
  gp.kernel = o.kernel;
  gp.eta = o.eta;
  LatticePoints pts =
      p.lattice == LatticeType::glass
          ? make_glass(p.dim, p.box.lo, p.box.hi,
                       static_cast<std::size_t>(std::max(2.0, std::round(p.n_particles))), gp)
          : make_lattice(p.lattice, p.dim, p.box.lo, p.box.hi, p.n_particles);
  double V = 1;
  for (int a = 0; a < p.dim; ++a) V *= p.box.length(a);
  const std::size_t n = pts.size();
  GasState& g = ic.gas;
  // The points become the positions (no copy: the set-up's peak is the state alone).
  g.x = std::move(pts.x);
  g.y = std::move(pts.y);
  g.z = std::move(pts.z);
  g.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.m[i] = p.rho * V / static_cast<double>(n);
    g.u[i] = p.u;
  }
  finish_with(g, p.dim, o.eta, [&p](std::size_t) { return p.rho; });
  return ic;
}

}  // namespace orbita::sph
