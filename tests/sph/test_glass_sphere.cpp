// Stretched spheres (Evrard profile): exact mass profile, density, smooth edge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> radii(const LatticePoints& p) {
  std::vector<double> r(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    r[i] = std::sqrt(p.x[i] * p.x[i] + p.y[i] * p.y[i] + p.z[i] * p.z[i]);
  return r;
}

TEST(StretchedSphere, EnclosedMassFollowsEvrardProfileExactly) {
  // rho = M/(2 pi R^2 r): M(<r)/M = (r/R)^2. Rank mapping puts point k at mass fraction
  // (k + 1/2)/n, so the count inside any r differs from n (r/R)^2 by at most 1 (+ bisection 1e-12).
  SphereParams p;
  p.n = 3000;
  p.lattice = LatticeType::close_packed;  // also for a lattice, whatever its radial shells
  const LatticePoints s = power_law_sphere(p, 1.0);
  ASSERT_EQ(s.size(), 3000u);
  const std::vector<double> r = radii(s);
  for (double x : {0.1, 0.25, 0.5, 0.75, 0.9, 1.0}) {
    const auto inside = std::count_if(r.begin(), r.end(), [&](double v) { return v < x; });
    EXPECT_NEAR(static_cast<double>(inside), 3000 * x * x, 1.0) << "r = " << x;
  }
  EXPECT_LT(*std::max_element(r.begin(), r.end()), 1.0);
}

TEST(StretchedSphere, GlassSphereSphDensityMatchesProfile) {
  // SPH density of the glass-based Evrard sphere (cubic kernel, eta 1.2, adaptive h) in radial
  // shells of 0.2 < r/R < 0.7 against M/(2 pi R^2 r). At n = 3000 h ~ 0.1-0.2 R: the kernel
  // average of a 1/r profile over h biases rho by O((h/r)^2) ~ 3 % at r = 0.2 and the glass
  // scatter is ~1 % per particle (averaged in shells), so 5 % per shell (measured <= 0.2 %).
  SphereParams p;
  p.n = 3000;
  const LatticePoints s = power_law_sphere(p, 1.0);
  InitialConditions ic;
  ic.dim = 3;
  ic.box = Box{{-100, -100, -100}, {100, 100, 100}, {false, false, false}};
  ic.gas.resize(s.size());
  std::vector<double> rho(s.size());
  const std::vector<double> r = radii(s);
  for (std::size_t i = 0; i < s.size(); ++i) {
    ic.gas.x[i] = s.x[i];
    ic.gas.y[i] = s.y[i];
    ic.gas.z[i] = s.z[i];
    ic.gas.m[i] = 1.0 / static_cast<double>(s.size());
    ic.gas.u[i] = 0.05;
    rho[i] = 1.0 / (2 * kPi * std::max(r[i], 1e-3));
  }
  SphOptions o;
  finish_particles(ic.gas, 3, o.eta, rho);
  sim::GasSystem sim({o}, std::move(ic));
  const GasState& g = sim.gas();
  for (double lo = 0.2; lo < 0.69; lo += 0.1) {
    double sum = 0, want = 0;
    int count = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double ri = std::sqrt(g.x[i] * g.x[i] + g.y[i] * g.y[i] + g.z[i] * g.z[i]);
      if (ri < lo || ri >= lo + 0.1) continue;
      sum += g.rho[i];
      want += 1.0 / (2 * kPi * ri);
      ++count;
    }
    ASSERT_GT(count, 40);
    std::printf("shell %.1f-%.1f: rho/analytic %.4f (%d particles)\n", lo, lo + 0.1, sum / want,
                count);
    EXPECT_NEAR(sum / want, 1.0, 0.05) << "shell at r = " << lo;
  }
}

TEST(StretchedSphere, GlassEdgeIsIsotropicLatticeEdgeIsNot) {
  // Facets: a sphere cut from a cubic-symmetric lattice has a direction-dependent surface. Count
  // the outer 10 % of the points (by radius) in cones of half-angle 0.3 rad about the 6 axis
  // and the 8 body-diagonal directions; anisotropy = |mean axis count - mean diagonal count| /
  // overall mean. A glass has no preferred direction: its value is the counting noise,
  // ~sqrt(1/(6 n_cone) + 1/(8 n_cone)) ~ 0.1 at ~15 points per cone.
  auto anisotropy = [](LatticeType t, double n) {
    SphereParams p;
    p.n = n;
    p.lattice = t;
    const LatticePoints s = power_law_sphere(p, 0.0);  // uniform: no dilution by the stretch
    const std::vector<double> r = radii(s);
    const double r_cut = std::cbrt(0.9);  // outer 10 % of the mass
    double axis = 0, diag = 0;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          const int nz = (a != 0) + (b != 0) + (c != 0);
          if (nz != 1 && nz != 3) continue;
          const double nn = std::sqrt(static_cast<double>(nz));
          int cnt = 0;
          for (std::size_t i = 0; i < s.size(); ++i)
            if (r[i] >= r_cut &&
                (a * s.x[i] + b * s.y[i] + c * s.z[i]) / (nn * r[i]) > std::cos(0.3))
              ++cnt;
          (nz == 1 ? axis : diag) += cnt;
        }
    axis /= 6;
    diag /= 8;
    return std::abs(axis - diag) / (0.5 * (axis + diag));
  };
  // Measured at n = 3000: glass 0.093 (the noise estimate), fcc 0.64 (n = 6000: 0.10, 0.24).
  // Bounds: glass below twice the noise estimate, fcc above 4x it, i.e. resolved facets.
  const double glass = anisotropy(LatticeType::glass, 3000);
  const double fcc = anisotropy(LatticeType::close_packed, 3000);
  std::printf("outer-shell axis/diagonal anisotropy: glass %.3f, fcc %.3f\n", glass, fcc);
  EXPECT_LT(glass, 0.2);
  EXPECT_GT(fcc, 0.4);
}

}  // namespace
}  // namespace orbita::sph
