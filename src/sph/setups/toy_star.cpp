#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

InitialConditions toy_star_setup(const ToyStarParams& p, const SphOptions& o) {
  if (o.eos.type != EosType::polytropic)
    throw InputError("toy_star setup needs a polytropic EOS ([eos] type = \"polytropic\")");
  const double g1 = o.eos.gamma - 1.0, nu2 = p.nu * p.nu, R = p.radius;
  auto density = [&](double x) {
    const double s = g1 * nu2 * (R * R - x * x) / (2.0 * o.eos.K * o.eos.gamma);
    return s > 0 ? std::pow(s, 1.0 / g1) : 0.0;
  };
  // Cumulative mass on a fine grid (trapezoid), then equal-mass particles at the mass midpoints.
  const int ng = 20000;
  std::vector<double> xg(ng + 1), mc(ng + 1, 0.0);
  for (int k = 0; k <= ng; ++k) xg[k] = -R + 2.0 * R * k / ng;
  for (int k = 1; k <= ng; ++k)
    mc[k] = mc[k - 1] + 0.5 * (density(xg[k - 1]) + density(xg[k])) * (xg[k] - xg[k - 1]);
  const auto n = static_cast<std::size_t>(std::max(2.0, std::round(p.n_particles)));
  const double M = mc[ng];
  InitialConditions ic;
  ic.dim = 1;
  ic.box = Box{{-2 * R, 0, 0}, {2 * R, 0, 0}, {false, false, false}};
  GasState& g = ic.gas;
  g.resize(n);
  std::vector<double> rho(n);
  int k = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double target = M * (i + 0.5) / n;
    while (k < ng && mc[k] < target) ++k;
    const double f = (target - mc[k - 1]) / (mc[k] - mc[k - 1]);
    g.x[i] = xg[k - 1] + f * (xg[k] - xg[k - 1]);
    g.m[i] = M / n;
    g.vx[i] = p.amplitude * g.x[i];
    rho[i] = std::max(density(g.x[i]), 1e-3 * density(0.0));
  }
  finish_particles(g, 1, o.eta, rho);
  return ic;
}

}  // namespace orbita::sph
