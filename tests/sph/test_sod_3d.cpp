// Sod shock tube in 3D (close-packed lattices, periodic tube) at t = 0.2 against the exact
// Riemann solution, binned in x.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "orbita/analysis/riemann.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

using analysis::ExactRiemann;

constexpr double kGamma = 5.0 / 3.0, kTime = 0.2;

struct Binned {
  std::vector<double> x, rho, h;  // bin centres, mean particle density and h (empty bins: rho < 0)
};

// Mean density of the particles in bins of width dx over [-0.5, 0.5) (the region the mirrored
// waves from x = +-1 do not reach by t = 0.2).
Binned bin_profile(const GasState& g, double dx) {
  const int nb = static_cast<int>(std::lround(1.0 / dx));
  Binned b;
  std::vector<double> sum(nb, 0.0), hs(nb, 0.0), n(nb, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const int k = static_cast<int>(std::floor((g.x[i] + 0.5) / dx));
    if (k < 0 || k >= nb) continue;
    sum[k] += g.rho[i];
    hs[k] += g.h[i];
    n[k] += 1;
  }
  for (int k = 0; k < nb; ++k) {
    b.x.push_back(-0.5 + (k + 0.5) * dx);
    b.rho.push_back(n[k] > 0 ? sum[k] / n[k] : -1.0);
    b.h.push_back(n[k] > 0 ? hs[k] / n[k] : 0.0);
  }
  return b;
}

// Exact density averaged over a bin (the profile has jumps inside bins).
double exact_bin(const ExactRiemann& ex, double xc, double dx) {
  constexpr int kSub = 32;
  double s = 0;
  for (int j = 0; j < kSub; ++j)
    s += ex.sample((xc - 0.5 * dx + (j + 0.5) * dx / kSub) / kTime).rho;
  return s / kSub;
}

TEST(Sod3D, TubeSetupHasEqualMassesAndTheRequestedStates) {
  SphOptions o;
  o.eos.gamma = kGamma;
  SodParams p;
  p.dim = 3;
  p.n_particles = 20000;
  const InitialConditions ic = sod_setup(p, o);
  EXPECT_EQ(ic.dim, 3);
  EXPECT_TRUE(ic.box.periodic[1] && ic.box.periodic[2]);
  // Default width 0.125: the left lattice has 8 x 8 x 66 fcc cells, the right 4 x 4 x 33, the
  // nearest to 20000 particles with 8:1 numbers -> identical masses.
  EXPECT_EQ(ic.gas.size(), 16896u + 2112u);
  double mmin = 1e300, mmax = 0, mass_left = 0;
  for (std::size_t i = 0; i < ic.gas.size(); ++i) {
    mmin = std::min(mmin, ic.gas.m[i]);
    mmax = std::max(mmax, ic.gas.m[i]);
    if (ic.gas.x[i] < 0) mass_left += ic.gas.m[i];
  }
  EXPECT_NEAR(mmax / mmin, 1.0, 1e-12);
  EXPECT_NEAR(mass_left, 1.0 * 0.125 * 0.125, 1e-12);  // rho_l V_l
}

TEST(Sod3D, MatchesExactSolutionAtTimePointTwo) {
  // 3D tube [-1, 1) x [0, 0.09375)^2, 10692 particles (left fcc cell 0.0152, h_left ~ 0.012),
  // gamma = 5/3, cubic kernel, alpha = 1 viscosity + conductivity, 50 bins of 0.02 over
  // |x| < 0.5. Measured L1(rho) = 0.0079 (the same as with the 0.125-wide, 19008-particle tube:
  // the lattice keeps the flow planar, so the cross-section only has to exceed twice the kernel
  // support). The error is the smearing of contact and shock over ~3 h and scales ~ h, so 0.01
  // (the acceptance level) leaves ~25% margin, while a wrong shock speed or missing
  // viscosity gives several times more. Interfaces (rightmost bin above each jump's midpoint
  // density) within 2 local h, as the 1D test; the 0.02 bins add at most 0.01 to that error.
  SphOptions o;
  o.eos.gamma = kGamma;
  SodParams p;
  p.dim = 3;
  p.width = 0.09375;  // 6 left / 3 right fcc cells across: wider than 2 x the kernel support
  p.n_particles = 11250;
  sim::GasSystem sim({o}, sod_setup(p, o));
  sim.run_to(kTime);
  const ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, kGamma);
  constexpr double dx = 0.02;  // > the right lattice plane spacing (0.015): no empty bins
  const Binned b = bin_profile(sim.gas(), dx);
  double l1 = 0;
  int used = 0;
  for (std::size_t k = 0; k < b.x.size(); ++k) {
    if (b.rho[k] < 0) continue;
    l1 += std::abs(b.rho[k] - exact_bin(ex, b.x[k], dx));
    ++used;
  }
  l1 /= used;
  // Interfaces: the rightmost bin above the midpoint density of each jump.
  const double rs = ex.rho_star(false), rl = ex.rho_star(true);
  const double xs_exact = ex.right_shock_speed() * kTime, xc_exact = ex.u_star() * kTime;
  double xs = -1, xc = -1, hs = 0, hc = 0;
  for (std::size_t k = 0; k < b.x.size(); ++k) {
    if (b.rho[k] > 0.5 * (rs + 0.125)) xs = b.x[k], hs = b.h[k];
    if (b.rho[k] > 0.5 * (rl + rs) && b.x[k] < 0.5 * (xc_exact + xs_exact))
      xc = b.x[k], hc = b.h[k];
  }
  std::printf(
      "Sod 3D: N = %zu, binned L1(rho) = %.4f (%d bins of 0.02), shock %.4f (exact %.4f, h %.4f), "
      "contact %.4f (exact %.4f, h %.4f)\n",
      sim.gas().size(), l1, used, xs, xs_exact, hs, xc, xc_exact, hc);
  EXPECT_EQ(used, 50);
  EXPECT_LE(l1, 0.01);
  EXPECT_NEAR(xs, xs_exact, 2 * hs);
  EXPECT_NEAR(xc, xc_exact, 2 * hc);
}

}  // namespace
}  // namespace orbita::sph
