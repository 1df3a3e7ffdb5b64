#include "body_potential.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/gravity/gravity.hpp"

namespace orbita::sim {

double body_potential(const sph::GasState& g, const PointMasses& p, const std::vector<double>& eps,
                      const gravity::TreeOptions& forces, bool soften_pairs, bool pairs) {
  const std::size_t np = p.size();
  if (np == 0) return 0.0;
  const auto gv = gravity::GasView::of(g.x, g.y, g.z, g.m, g.h);
  std::vector<double> sx(g.size()), sy(g.size()), sz(g.size());
  std::vector<Vec3> pacc(np, Vec3::Zero());
  double W =
      gravity::point_mass_gas_forces(gv, gravity::PointView::of(p.pos, p.mass, &eps), forces,
                                     gravity::GasOutput{sx.data(), sy.data(), sz.data(), nullptr},
                                     gravity::PointOutput{pacc.data(), nullptr});
  const double G = forces.G;
  if (!pairs) return W;
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = i + 1; j < np; ++j) {
      const double e = soften_pairs ? std::max(eps[i], eps[j]) : 0.0;
      W -= G * p.mass[i] * p.mass[j] / std::sqrt((p.pos[j] - p.pos[i]).squaredNorm() + e * e);
    }
  return W;
}

}  // namespace orbita::sim
