// Density of perfect periodic lattices: the solver against the infinite-lattice sum, and the
// discreteness error of each kernel at its Phantom default eta (Price et al. 2018, table of
// hfact: cubic 1.2, quartic 1.1, quintic 1.0, Wendland C2 1.3, C4 1.5, C6 1.6), with and without
// the Dehnen & Aly (2012) self-contribution correction ([sph] self_correction).
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/kernels/kernels.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/lattice.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

// Periodic unit box in `dim` dimensions with a lattice whose cells tile it exactly: 1D 60 points,
// 2D square 30^2 / triangular 26 x 30 rows (cell aspect 0.866 vs ideal sqrt(3)/2: 0.1 % strain),
// 3D simple cubic 16^3 / fcc 10^3 cells x 4.
UniformParams periodic_lattice(int dim, LatticeType type) {
  UniformParams p;
  p.dim = dim;
  p.lattice = type;
  p.rho = 2.5;
  p.n_particles = dim == 1   ? 60
                  : dim == 2 ? (type == LatticeType::cubic ? 900 : 780)
                             : (type == LatticeType::cubic ? 4096 : 4000);
  for (int a = dim; a < 3; ++a) {
    p.box.lo[a] = p.box.hi[a] = 0;
    p.box.periodic[a] = false;
  }
  return p;
}

// Mean of rho/rho0 - 1 from the solver's adaptive-h density; *spread = its max - min.
double solver_error(kernels::KernelKind k, double eta, int dim, LatticeType type, double* spread,
                    kernels::SelfCorrection mode = kernels::SelfCorrection::automatic) {
  SphOptions o;
  o.kernel = k;
  o.eta = eta;
  o.h_mode = HMode::adaptive;
  o.self_correction = mode;
  const UniformParams p = periodic_lattice(dim, type);
  sim::GasSystem sim({o}, uniform_setup(p, o));
  const GasState& g = sim.gas();
  double lo = 1e300, hi = -1e300, sum = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double e = g.rho[i] / p.rho - 1.0;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
    sum += e;
  }
  *spread = hi - lo;
  return sum / static_cast<double>(g.size());
}

struct Case {
  kernels::KernelKind kernel;
  double eta;
};
const Case phantom_defaults[] = {
    {kernels::KernelKind::cubic, 1.2},       {kernels::KernelKind::gaussian, 1.2},
    {kernels::KernelKind::quartic, 1.1},     {kernels::KernelKind::quintic, 1.0},
    {kernels::KernelKind::wendland_c2, 1.3}, {kernels::KernelKind::wendland_c4, 1.5},
    {kernels::KernelKind::wendland_c6, 1.6}};

TEST(LatticeDensity, SolverMatchesInfiniteLatticeSum) {
  // The periodic-box solver density (tree, minimum images, Newton-Raphson h) must equal the
  // independent direct sum over the infinite lattice. Every lattice site is equivalent, so the
  // spread across particles is round-off plus the h tolerance (1e-6 in h changes rho only through
  // the aliasing term, < 1e-7); the triangular lattice carries a 0.1 % strain (cells tile the
  // unit box), which shifts its aliasing sum by up to ~1e-5 of rho. Hence 2e-7 (5e-5 strained).
  // Uncorrected for every kernel; with the Dehnen & Aly correction for the Wendland kernels in
  // 3D (the lattice reference solves the same rho = sum - eps m W(0, h) self-consistently).
  for (const Case& c : phantom_defaults)
    for (int dim : {1, 2, 3})
      for (LatticeType t : {LatticeType::cubic, LatticeType::close_packed})
        for (bool corrected : {false, true}) {
          if (dim == 1 && t == LatticeType::close_packed) continue;
          if (corrected && (dim != 3 || !kernels::is_wendland(c.kernel))) continue;
          double spread = 0;
          const double got = solver_error(
              c.kernel, c.eta, dim, t, &spread,
              corrected ? kernels::SelfCorrection::dehnen_aly : kernels::SelfCorrection::none);
          const double want = lattice_density_error(c.kernel, t, dim, c.eta, corrected);
          const bool strained = dim == 2 && t == LatticeType::close_packed;
          EXPECT_NEAR(got, want, strained ? 5e-5 : 2e-7)
              << kernels::kernel_name(c.kernel) << " dim " << dim << " lattice "
              << static_cast<int>(t) << " corrected " << corrected;
          EXPECT_LT(spread, strained ? 5e-5 : 2e-7)
              << kernels::kernel_name(c.kernel) << " dim " << dim;
        }
}

TEST(LatticeDensity, TenthOfAPercentAtPhantomDefaults) {
  // The bound, 0.1 %, at each kernel's Phantom default eta, on every lattice where the
  // kernel's discreteness error allows it (infinite-lattice values, relative rho error):
  //   gaussian 1.2:  <= 2.3e-4 everywhere         quartic 1.1:  <= 8.1e-4 everywhere
  //   quintic 1.0:   <= 1.7e-4 everywhere         cubic 1.2: square -2.4e-4, triangular -8.8e-4,
  //   simple cubic +8.3e-4; but fcc -2.0e-3 and the 1D line +1.8e-3 (see MeasuredExceedances).
  //   Wendland: +0.2 % to +1 % everywhere uncorrected; with the Dehnen & Aly correction (the
  //   default, self_correction = "auto", in 3D): fcc C2 -7.5e-4, C4 +5.3e-5, C6 +2.2e-5, simple
  //   cubic C6 +8.2e-4; simple cubic C2 +2.0e-3 and C4 +1.08e-3 exceed it (MeasuredExceedances).
  struct Where {
    kernels::KernelKind kernel;
    double eta;
    int dim;
    LatticeType type;
  };
  std::vector<Where> cases;
  for (kernels::KernelKind k :
       {kernels::KernelKind::gaussian, kernels::KernelKind::quartic, kernels::KernelKind::quintic})
    for (int dim : {1, 2, 3})
      for (LatticeType t : {LatticeType::cubic, LatticeType::close_packed})
        if (dim > 1 || t == LatticeType::cubic)
          cases.push_back({k,
                           k == kernels::KernelKind::gaussian
                               ? 1.2
                               : (k == kernels::KernelKind::quartic ? 1.1 : 1.0),
                           dim, t});
  for (int dim : {2, 3})
    cases.push_back({kernels::KernelKind::cubic, 1.2, dim, LatticeType::cubic});
  cases.push_back({kernels::KernelKind::cubic, 1.2, 2, LatticeType::close_packed});
  cases.push_back({kernels::KernelKind::wendland_c2, 1.3, 3, LatticeType::close_packed});
  cases.push_back({kernels::KernelKind::wendland_c4, 1.5, 3, LatticeType::close_packed});
  cases.push_back({kernels::KernelKind::wendland_c6, 1.6, 3, LatticeType::close_packed});
  cases.push_back({kernels::KernelKind::wendland_c6, 1.6, 3, LatticeType::cubic});
  for (const Where& w : cases) {
    double spread = 0;
    EXPECT_LT(std::abs(solver_error(w.kernel, w.eta, w.dim, w.type, &spread)), 1e-3)
        << kernels::kernel_name(w.kernel) << " dim " << w.dim << " lattice "
        << static_cast<int>(w.type);
  }
}

TEST(LatticeDensity, MeasuredExceedances) {
  // Where 0.1 % does not hold at the Phantom default, the error is the kernel's, not the code's:
  // the solver reproduces the lattice sum (above) and the sum's value is pinned here to 5 % of
  // itself (the Poisson-sum aliasing of M4 at h = 1.2 spacing; it changes sign at eta = 1.24
  // on fcc, 1.0 and 2.0 on the line). A regression in the kernel or the lattice moves these.
  EXPECT_NEAR(lattice_density_error(kernels::KernelKind::cubic, LatticeType::close_packed, 3, 1.2),
              -2.0e-3, 1e-4);
  EXPECT_NEAR(lattice_density_error(kernels::KernelKind::cubic, LatticeType::cubic, 1, 1.2), 1.8e-3,
              1e-4);
  // Dehnen & Aly's eps is fitted on glasses: it removes the fcc bias (within 0.1 %) but leaves
  // part of the larger simple-cubic one (uncorrected +9.8e-3 and +2.9e-3).
  EXPECT_NEAR(
      lattice_density_error(kernels::KernelKind::wendland_c2, LatticeType::cubic, 3, 1.3, true),
      2.0e-3, 1e-4);
  EXPECT_NEAR(
      lattice_density_error(kernels::KernelKind::wendland_c4, LatticeType::cubic, 3, 1.5, true),
      1.08e-3, 5e-5);
  // Partition of unity of the B-splines on a line at h = spacing: exact to round-off.
  EXPECT_NEAR(lattice_density_error(kernels::KernelKind::cubic, LatticeType::cubic, 1, 1.0), 0.0,
              1e-13);
  EXPECT_NEAR(lattice_density_error(kernels::KernelKind::quintic, LatticeType::cubic, 1, 2.0), 0.0,
              1e-13);
}

TEST(LatticeDensity, WendlandBiasIsPositiveAndShrinksWithNeighbours) {
  // Dehnen & Aly (2012): non-negative Fourier transform -> every aliasing term is positive.
  for (kernels::KernelKind k : {kernels::KernelKind::wendland_c2, kernels::KernelKind::wendland_c4,
                                kernels::KernelKind::wendland_c6})
    for (LatticeType t : {LatticeType::cubic, LatticeType::close_packed}) {
      double prev = 1.0;
      for (double eta : {1.2, 1.4, 1.6, 1.8, 2.0, 2.2}) {
        const double e = lattice_density_error(k, t, 3, eta);
        EXPECT_GT(e, 0.0) << kernels::kernel_name(k) << " eta " << eta;
        EXPECT_LT(e, prev) << kernels::kernel_name(k) << " eta " << eta;
        prev = e;
      }
    }
}

TEST(LatticeDensity, SelfContributionCorrectionIsTheDefaultForWendlandIn3D) {
  // "auto" applies it: the solver's fcc density is then within 0.1 % (TenthOfAPercent above),
  // from 0.69 %, 0.19 % and 0.12 % with self_correction = "none". Here: auto is bit for bit the
  // explicit "dehnen_aly" in 3D, and "none" on the same lattice keeps the uncorrected bias.
  double spread = 0;
  const double automatic =
      solver_error(kernels::KernelKind::wendland_c4, 1.5, 3, LatticeType::close_packed, &spread);
  const double explicit_on =
      solver_error(kernels::KernelKind::wendland_c4, 1.5, 3, LatticeType::close_packed, &spread,
                   kernels::SelfCorrection::dehnen_aly);
  EXPECT_EQ(automatic, explicit_on);
  EXPECT_LT(std::abs(automatic), 1e-4);
  for (const Case& c : phantom_defaults) {
    if (!kernels::is_wendland(c.kernel)) continue;
    const double raw = lattice_density_error(c.kernel, LatticeType::close_packed, 3, c.eta);
    EXPECT_GT(raw, 1e-3) << kernels::kernel_name(c.kernel);
  }
}

}  // namespace
}  // namespace orbita::sph
