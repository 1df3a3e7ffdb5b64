// Gresho-Chan vortex: the steady, pressure-supported rotation against its analytic v_phi(r).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

double vphi_exact(double r) {
  return r < 0.2 ? 5 * r : (r < 0.4 ? 2 - 5 * r : 0.0);
}

// L1 norms of v_phi - v_phi,exact over the particles with r < 0.5 (vortex and rim), per particle
// (equal areas: the area-weighted norm). `binned`: of the azimuthal average in 25 radial bins
// of width 0.02 (the profile error, without the particles' velocity noise), weighted by the
// bins' particle counts.
struct L1 {
  double particles, binned;
};
L1 l1_vphi(const GasState& g) {
  constexpr int nb = 25;
  double sum = 0, bin_dv[nb] = {};
  int bin_n[nb] = {}, n = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r = std::hypot(g.x[i], g.y[i]);
    if (r >= 0.5 || r == 0) continue;
    const double dv = (g.x[i] * g.vy[i] - g.y[i] * g.vx[i]) / r - vphi_exact(r);
    sum += std::abs(dv);
    const int b = std::min(nb - 1, static_cast<int>(r / 0.02));
    bin_dv[b] += dv;
    ++bin_n[b];
    ++n;
  }
  double binned = 0;
  for (int b = 0; b < nb; ++b) binned += std::abs(bin_dv[b]);  // = sum_b n_b |<dv>_b|
  return {sum / n, binned / n};
}

TEST(Gresho, VortexStaysCloseToTheSteadyStateAtTimeOne) {
  // The scene's scheme (M6 quintic, eta 1.0, Cullen-Dehnen switch, no conductivity) on the
  // 65 x 64 close-packed lattice, to t = 1. Measured: L1 per particle 0.0955, binned profile
  // 0.0662 (the profile error is mostly the smoothing of the v_phi peak at r = 0.2, not noise);
  // Wendland C4 at eta 1.5 gives 0.104 per particle. Standard SPH is known to be poor on this
  // test (E0 error of the pressure gradient, Springel 2010 sec. 8.3; Dehnen & Aly 2012 sec. 6.2);
  // the bounds, 0.12 and 0.08, are regression guards 25 % above the (deterministic) measurement,
  // and the initial state's error (exact velocities at the lattice sites) must be round-off.
  SphOptions o;
  o.kernel = kernels::KernelKind::quintic;
  o.eta = 1.0;
  o.av_switch = ViscositySwitch::cullen_dehnen;
  o.conductivity = false;
  o.eos.type = EosType::adiabatic;
  o.eos.gamma = 5.0 / 3.0;
  GreshoParams p;
  p.n_particles = 4096;
  sim::GasSystem sim({o}, gresho_setup(p, o));
  const L1 l1_0 = l1_vphi(sim.gas());
  sim.run_to(1.0);
  const L1 l1 = l1_vphi(sim.gas());
  std::printf("Gresho L1(v_phi) at t = 1: per particle %.4f, binned profile %.4f (%zu particles)\n",
              l1.particles, l1.binned, sim.gas().size());
  EXPECT_LT(l1_0.particles, 1e-12);
  EXPECT_LT(l1.particles, 0.12);
  EXPECT_LT(l1.binned, 0.08);
}

}  // namespace
}  // namespace orbita::sph
