// Glass initial conditions: density scatter against a random distribution and a lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/lattice.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

// Scatter (standard deviation about the mean) of rho/rho0 with the solver's adaptive-h density;
// the mean offset is the kernel's bias (Wendland: Dehnen & Aly 2012), not disorder.
double density_rms(int dim, LatticeType type, double n, int iterations, kernels::KernelKind k,
                   double eta) {
  SphOptions o;
  o.kernel = k;
  o.eta = eta;
  UniformParams p;
  p.dim = dim;
  p.n_particles = n;
  p.rho = 1.0;
  // With an explicit iteration count the glass is made here; the setup only sizes the state.
  p.lattice = iterations >= 0 ? LatticeType::cubic : type;
  for (int a = dim; a < 3; ++a) {
    p.box.lo[a] = p.box.hi[a] = 0;
    p.box.periodic[a] = false;
  }
  InitialConditions ic = uniform_setup(p, o);
  if (iterations >= 0) {  // override the relaxation (0: the random start)
    GlassParams g;
    g.kernel = k;
    g.eta = eta;
    g.iterations = iterations;
    const LatticePoints pts = make_glass(dim, p.box.lo, p.box.hi, ic.gas.size(), g);
    ic.gas.x = pts.x;
    ic.gas.y = pts.y;
    ic.gas.z = pts.z;
  }
  sim::GasSystem sim({o}, std::move(ic));
  const GasState& gs = sim.gas();
  double s1 = 0, s2 = 0;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    s1 += gs.rho[i];
    s2 += gs.rho[i] * gs.rho[i];
  }
  const double count = static_cast<double>(gs.size()), mean = s1 / count;
  return std::sqrt(std::max(0.0, s2 / count - mean * mean)) / mean;
}

TEST(Glass, DensityScatterBelowOnePercentAndFarBelowRandom) {
  // A Poisson start has a density scatter of order 1/sqrt(N_neigh) and worse (measured: 3D
  // 58 neighbours 29 %, 2D 18 neighbours 72 %, the adaptive h chasing clumps); the relaxed
  // glass is limited by its residual disorder (measured 0.54 % in 2D, 0.46 % in 3D). Bounds:
  // < 1 % and at least 20x better than the random start (measured 134x and 63x).
  for (int dim : {2, 3}) {
    const double n = dim == 2 ? 1600 : 3000;
    const double random =
        density_rms(dim, LatticeType::glass, n, 0, kernels::KernelKind::cubic, 1.2);
    const double glass =
        density_rms(dim, LatticeType::glass, n, -1, kernels::KernelKind::cubic, 1.2);
    std::printf("dim %d: density rms random %.4f, glass %.5f\n", dim, random, glass);
    EXPECT_LT(glass, 1e-2) << "dim " << dim;
    EXPECT_GT(random / glass, 20.0) << "dim " << dim;
  }
}

TEST(Glass, QuinticGlassAtItsOwnEta) {
  // The setup relaxes with the run's kernel: the M6 quintic at eta = 1.0 (KH and Gresho scenes),
  // measured 0.23 %; bound 1 % as above. And the Wendland C2 (Phantom eta 1.3): scatter 1 %
  // bound too (its ~1 % mean bias is excluded by construction).
  EXPECT_LT(density_rms(2, LatticeType::glass, 1600, -1, kernels::KernelKind::quintic, 1.0), 1e-2);
  EXPECT_LT(density_rms(2, LatticeType::glass, 1600, -1, kernels::KernelKind::wendland_c2, 1.3),
            1e-2);
}

TEST(Glass, DeterministicInsideTheBoxAndIsotropic) {
  GlassParams g;
  const LatticePoints a = make_glass(2, {0, 0, 0}, {2, 1, 0}, 800, g);
  const LatticePoints b = make_glass(2, {0, 0, 0}, {2, 1, 0}, 800, g);
  ASSERT_EQ(a.size(), 800u);
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.x[i], b.x[i]);
    EXPECT_EQ(a.y[i], b.y[i]);
    EXPECT_GE(a.x[i], 0.0);
    EXPECT_LT(a.x[i], 2.0);
    EXPECT_GE(a.y[i], 0.0);
    EXPECT_LT(a.y[i], 1.0);
    mx += a.x[i];
    my += a.y[i];
  }
  // Uniform filling: the centroid of 800 points is at the box centre to ~3 spacings/sqrt(N).
  EXPECT_NEAR(mx / 800, 1.0, 0.02);
  EXPECT_NEAR(my / 800, 0.5, 0.02);
}

// The tiled glass: 27,000 points in the unit cube as 8 copies of one periodic 15^3 tile. Each
// copy is the tile moved by whole tile widths, and the seams are invisible to the density:
// particles within a kernel radius of a tile face scatter no more than the rest (a misplaced or
// unwrapped copy would pile points up there, or leave a gap).
TEST(Glass, TiledGlassCopiesOnePeriodicTileSeamlessly) {
  GlassParams g;
  g.tile_points = 3375;
  const LatticePoints pts = make_glass(3, {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, 27000, g);
  ASSERT_EQ(pts.size(), 27000u);
  for (std::size_t i = 0; i < 3375; ++i) {
    EXPECT_NEAR(pts.x[i + 3375], pts.x[i] + 0.5, 1e-15);      // tile (1, 0, 0)
    EXPECT_NEAR(pts.y[i + 2 * 3375], pts.y[i] + 0.5, 1e-15);  // tile (0, 1, 0)
    EXPECT_NEAR(pts.z[i + 4 * 3375], pts.z[i] + 0.5, 1e-15);  // tile (0, 0, 1)
  }
  SphOptions o;
  UniformParams p;
  p.n_particles = 27000;  // 30^3: the cubic set-up sizes the state, the glass replaces it
  p.lattice = LatticeType::cubic;
  InitialConditions ic = uniform_setup(p, o);
  ic.gas.x = pts.x;
  ic.gas.y = pts.y;
  ic.gas.z = pts.z;
  sim::GasSystem sim({o}, std::move(ic));
  const GasState& gs = sim.gas();
  // Tile faces at -0.5, 0 (and 0.5 = -0.5 periodically) on each axis of the [-0.5, 0.5) box.
  auto near_face = [](double x) { return std::abs(x) < 0.05 || std::abs(x) > 0.45; };
  double s[2][3] = {};
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const int k = near_face(gs.x[i]) || near_face(gs.y[i]) || near_face(gs.z[i]) ? 1 : 0;
    s[k][0] += 1, s[k][1] += gs.rho[i], s[k][2] += gs.rho[i] * gs.rho[i];
  }
  double rms[2];
  for (int k = 0; k < 2; ++k) {
    const double mean = s[k][1] / s[k][0];
    rms[k] = std::sqrt(std::max(0.0, s[k][2] / s[k][0] - mean * mean)) / mean;
  }
  std::printf("tiled glass: density rms near tile faces %.5f, elsewhere %.5f\n", rms[1], rms[0]);
  EXPECT_LT(rms[1], 1e-2);
  EXPECT_LT(rms[0], 1e-2);
  EXPECT_LT(rms[1], 1.5 * rms[0]);
}

TEST(Glass, RejectsASupportWiderThanTheBox) {
  EXPECT_THROW(make_glass(3, {0, 0, 0}, {1, 1, 1}, 20, GlassParams{}), InputError);
}

}  // namespace
}  // namespace orbita::sph
