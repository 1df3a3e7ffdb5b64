// Sod shock tube at t = 0.2 against the exact Riemann solution.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/analysis/riemann.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

using orbita::analysis::ExactRiemann;
using orbita::analysis::Primitive;

struct SodResult {
  double l1_rho, shock_x, contact_x, h_shock, h_contact;
};

SodResult run_sod(SphOptions o, double n) {
  o.eos.gamma = 1.4;
  SodParams p;
  p.n_particles = n;
  sim::GasSystem sim({o}, sod_setup(p, o));
  sim.run_to(0.2);
  const ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  const GasState& g = sim.gas();
  SodResult r{0, 0, 0, 0, 0};
  int count = 0;
  // Interfaces: the last particle (scanning right to left) above the midpoint density.
  const double rs = ex.rho_star(false), rl = ex.rho_star(true);
  const double shock_mid = 0.5 * (rs + 0.125), contact_mid = 0.5 * (rl + rs);
  double xs = -1, xc = -1;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (std::abs(g.x[i]) > 0.5) continue;
    const Primitive e = ex.sample(g.x[i] / 0.2);
    r.l1_rho += std::abs(g.rho[i] - e.rho);
    ++count;
    if (g.rho[i] > shock_mid && g.x[i] > xs) {
      xs = g.x[i];
      r.h_shock = g.h[i];
    }
    if (g.rho[i] > contact_mid && g.x[i] > xc && g.x[i] < 0.3) {
      xc = g.x[i];
      r.h_contact = g.h[i];
    }
  }
  r.l1_rho /= count;
  r.shock_x = xs;
  r.contact_x = xc;
  return r;
}

TEST(Sod, MatchesExactSolutionAtTimePointTwo) {
  // 1D, 900 equal-mass particles (800 left, 100 right), cubic kernel, alpha = 1 viscosity and
  // conductivity. Price (2008, 2012) shows L1(rho) ~ 5e-3 at this resolution, set mostly by the
  // viscous smearing of shock and contact over ~3 h; the 0.01 bound is the standard
  // acceptance level. Interface positions (midpoint crossings) within 2 local h.
  SphOptions o;
  const SodResult r = run_sod(o, 900);
  const ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  const double xs = ex.right_shock_speed() * 0.2, xc = ex.u_star() * 0.2;
  std::printf(
      "Sod: L1(rho) = %.4f, shock %.4f (exact %.4f, h %.4f), contact %.4f (exact %.4f, h %.4f)\n",
      r.l1_rho, r.shock_x, xs, r.h_shock, r.contact_x, xc, r.h_contact);
  EXPECT_LE(r.l1_rho, 0.01);
  EXPECT_NEAR(r.shock_x, xs, 2 * r.h_shock);
  EXPECT_NEAR(r.contact_x, xc, 2 * r.h_contact);
}

}  // namespace
}  // namespace orbita::sph
