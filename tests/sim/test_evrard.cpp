// Evrard (1988) collapse with tree self-gravity (modest N for the CI budget).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/gravity_setups.hpp"

namespace {

using orbita::sph::evrard_setup;
using orbita::sph::EvrardParams;

std::unique_ptr<orbita::sim::GasSystem> make_evrard(double n) {
  orbita::sph::SphOptions o;
  o.eos.type = orbita::sph::EosType::adiabatic;
  o.eos.gamma = 5.0 / 3.0;
  o.av_switch = orbita::sph::ViscositySwitch::cullen_dehnen;
  o.alpha_min = 0.0;
  o.alpha_max = 1.0;
  EvrardParams p;
  p.n_particles = n;
  orbita::sim::GasPhysics physics{o};
  orbita::sim::GravityOptions g;
  g.enabled = true;
  g.tree.theta = 0.5;
  g.tree.kernel = o.kernel;
  physics.gravity = g;
  return std::make_unique<orbita::sim::GasSystem>(physics, evrard_setup(p, o));
}

TEST(Evrard, SetupHasTheAnalyticProfile) {
  // M(<r) = r^2 for M = R = 1. The stretch mapping puts the k-th point by distance at the mass
  // fraction (k + 1/2)/n, so for any arrangement (the default glass, or a lattice) the setup has
  // exactly n particles and the fraction inside r = 0.5 is 1/4 to 1/n.
  for (auto lattice : {orbita::sph::LatticeType::glass, orbita::sph::LatticeType::close_packed}) {
    orbita::sph::SphOptions o;
    EvrardParams p;
    p.n_particles = 4000;
    p.lattice = lattice;
    const auto ic = evrard_setup(p, o);
    ASSERT_EQ(ic.gas.size(), 4000u);
    std::size_t inside = 0;
    double rmax = 0;
    for (std::size_t i = 0; i < ic.gas.size(); ++i) {
      const double r = std::hypot(ic.gas.x[i], ic.gas.y[i], ic.gas.z[i]);
      inside += r < 0.5;
      rmax = std::max(rmax, r);
    }
    EXPECT_NEAR(static_cast<double>(inside) / ic.gas.size(), 0.25, 1.0 / 4000);
    EXPECT_LT(rmax, 1.0);
    EXPECT_GT(rmax, 0.999);  // the last point at fraction 1 - 1/(2n): r = (1 - 1/8000)^(1/2)
  }
}

// N ~ 1000, to t = 3 with energies sampled every 0.1. Tolerances: at this resolution the energy
// error of the adaptive-h, no-grad-h-gravity scheme is dominated by the bounce (t ~ 1.1); the bound
// is 1 %; Phantom reaches 5e-3 at N = 10^4. The thermal peak / potential minimum lie at t ~ 1.0-1.2
// (Evrard 1988, fig. 2; Springel 2005): checked in [0.85, 1.35] given the sampling interval of 0.1
// and low-resolution softening of the central density peak.
TEST(Evrard, EnergyConservedAndBounceNearUnitTime) {
  auto sys = make_evrard(1000);
  const double E0 = sys->conserved().total();
  EXPECT_NEAR(sys->conserved().potential, -2.0 / 3.0, 0.05);  // -(2/3) G M^2 / R for rho ∝ 1/r
  double t_umax = 0, umax = 0, t_wmin = 0, wmin = 0, max_err = 0;
  for (int k = 1; k <= 30; ++k) {
    sys->run_to(0.1 * k);
    const orbita::Conserved e = sys->conserved();
    if (e.thermal > umax) umax = e.thermal, t_umax = sys->time();
    if (e.potential < wmin) wmin = e.potential, t_wmin = sys->time();
    max_err = std::max(max_err, std::abs(e.total() - E0) / std::abs(E0));
  }
  std::printf(
      "Evrard N=%zu: max |dE/E| = %.3e, thermal peak t = %.2f, potential minimum t = %.2f, "
      "steps = %llu\n",
      sys->gas().size(), max_err, t_umax, t_wmin, static_cast<unsigned long long>(sys->steps()));
  EXPECT_LT(max_err, 0.01);
  EXPECT_GT(t_umax, 0.85);
  EXPECT_LT(t_umax, 1.35);
  EXPECT_GT(t_wmin, 0.85);
  EXPECT_LT(t_wmin, 1.35);
  EXPECT_GT(umax, 3.0 * 0.05);  // the thermal energy rises well above its initial 0.05
}

}  // namespace
