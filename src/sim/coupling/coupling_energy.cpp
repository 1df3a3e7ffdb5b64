// GravityCoupling::potential_energy: the exact gravitational energy of the current state, for
// the diagnostics at output times (the force evaluations do not compute potentials).
//   W = 1/2 sum_i m_i phi_i (self-gravity, phi including the kernel self term)
//     + sum_{i,k} G m_i m_k phi(r_ik, max(h_i, eps_k))  (gas-point)
//     - sum_{k<l} G m_k m_l / sqrt(r_kl^2 + eps_kl^2)   (point-point; eps = 0 for WH bodies,
//                                                        whose map integrates the 1/r Hamiltonian)
#include <cmath>

#include "gravity_coupling.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/sim/coupling/coupled_system.hpp"

namespace orbita::sim::coupling {

double GravityCoupling::potential_energy(const sph::GasState& g) const {
  double W = 0;
  const auto gv = gravity::GasView::of(g.x, g.y, g.z, g.m, g.h);
  if (cfg_.gravity.enabled) {
    std::vector<double> ax, ay, az, phi;
    const auto out = gravity::GasOutput::of(g.size(), ax, ay, az, &phi);
    if (cfg_.gravity.method == GravityMethod::tree)
      gravity::tree_accelerations(gv, cfg_.gravity.tree, out);
    else
      gravity::direct_accelerations(gv, gv, cfg_.gravity.tree, out);
    W += gravity::potential_energy(gv, phi.data());
  }
  const std::size_t np = points_.size();
  if (np == 0) return W;
  const bool wh = cfg_.mode == PointMode::wisdom_holman;
  const std::vector<double> eps =
      wh ? std::vector<double>(np, cfg_.gravity.point_softening) : point_eps();
  std::vector<double> sx(g.size()), sy(g.size()), sz(g.size());
  std::vector<Vec3> pacc(np, Vec3::Zero());
  W += gravity::point_mass_gas_forces(gv, gravity::PointView::of(points_.pos, points_.mass, &eps),
                                      cfg_.gravity.tree,
                                      gravity::GasOutput{sx.data(), sy.data(), sz.data(), nullptr},
                                      gravity::PointOutput{pacc.data(), nullptr});
  const double G = cfg_.gravity.tree.G;
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = i + 1; j < np; ++j) {
      const double e = wh ? 0.0 : std::max(eps[i], eps[j]);
      W -= G * points_.mass[i] * points_.mass[j] /
           std::sqrt((points_.pos[j] - points_.pos[i]).squaredNorm() + e * e);
    }
  return W;
}

}  // namespace orbita::sim::coupling
