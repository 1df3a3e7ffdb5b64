// Density and smoothing length: lattices, Newton-Raphson convergence and the lecture's global h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "orbita/kernels/kernels.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

SphOptions base(kernels::KernelKind k, HMode mode) {
  SphOptions o;
  o.kernel = k;
  o.h_mode = mode;
  return o;
}

double max_relative_density_error(const GasState& g, double rho0) {
  double e = 0;
  for (std::size_t i = 0; i < g.size(); ++i) e = std::max(e, std::abs(g.rho[i] / rho0 - 1.0));
  return e;
}

// Lattice densities (all kernels, lattices and dimensions, against the infinite-lattice sum and
// the 0.1 % bound) are in test_lattice_density.cpp.

TEST(AdaptiveH, ConvergesOnAPerturbedLattice) {
  // Random displacements of 20 % of the spacing give density contrasts of tens of per cent;
  // after the Newton-Raphson solve every particle must satisfy rho = m (eta/h)^3 to 1e-4
  // (the bound; the iteration tolerance is 1e-6 in h, i.e. ~3e-6 in rho).
  SphOptions o = base(kernels::KernelKind::cubic, HMode::adaptive);
  UniformParams p;
  p.n_particles = 3000;
  InitialConditions ic = uniform_setup(p, o);
  std::mt19937 rng(7);
  const double dx = std::cbrt(1.0 / ic.gas.size());
  std::uniform_real_distribution<double> d(-0.2 * dx, 0.2 * dx);
  for (std::size_t i = 0; i < ic.gas.size(); ++i) {
    ic.gas.x[i] += d(rng);
    ic.gas.y[i] += d(rng);
    ic.gas.z[i] += d(rng);
  }
  sim::GasSystem sim({o}, std::move(ic));
  const GasState& g = sim.gas();
  double worst = 0, spread = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double rho_h = g.m[i] * std::pow(o.eta / g.h[i], 3);
    worst = std::max(worst, std::abs(g.rho[i] / rho_h - 1.0));
    spread = std::max(spread, std::abs(g.rho[i] - 1.0));
    EXPECT_GT(g.omega[i], 0.5);
    EXPECT_LT(g.omega[i], 1.5);
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(spread, 0.02) << "perturbation too weak to exercise the iteration";
}

TEST(GlobalH, LectureHFollowsMeanDensity) {
  // Lecture: h = h0 / <rho>^(1/3) with one h for all particles. With h0 = eta m^(1/3) the
  // result equals eta (m/<rho>)^(1/3) once the fixed-point iteration has converged; on a uniform
  // fcc lattice <rho> is 2.0e-3 below rho0 (M4 at eta = 1.2, test_lattice_density.cpp), so h
  // is within 1e-3 of eta (m/rho0)^(1/3).
  SphOptions o = base(kernels::KernelKind::cubic, HMode::global);
  UniformParams p;
  p.n_particles = 2000;
  p.rho = 3.0;
  sim::GasSystem sim({o}, uniform_setup(p, o));
  const GasState& g = sim.gas();
  const double want = o.eta * std::cbrt(g.m[0] / p.rho);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_DOUBLE_EQ(g.h[i], g.h[0]);
  EXPECT_NEAR(sim.hydro().global_h() / want, 1.0, 1e-3);
  EXPECT_LT(max_relative_density_error(g, p.rho), 3e-3);
}

}  // namespace
}  // namespace orbita::sph
