// Column projection with exact pixel integrals: analytic single-particle profile, exact mass
// conservation at any resolution, sub-pixel particles, boundary fractions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/maps/column.hpp"

namespace orbita::maps {
namespace {

using kernels::KernelKind;

// Column density of the cubic spline with h = 1 at projected distance s, by composite Simpson
// integration of the 3D kernel along the line of sight: independent of ProjectedKernel's tables.
double sigma_cubic(double s) {
  using W = kernels::Kernel<kernels::CubicKernel, 3>;
  const double zmax = std::sqrt(std::max(0.0, 4.0 - s * s));
  if (zmax == 0) return 0.0;
  const int n = 1000;
  const double dz = zmax / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double z = k * dz, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    sum += w * W::W(std::hypot(s, z), 1.0);
  }
  return 2 * sum * dz / 3;
}

SphSample particles(const std::vector<std::array<double, 4>>& uvmh) {
  SphSample p;
  for (const auto& [u, v, m, h] : uvmh) {
    p.u.push_back(u), p.v.push_back(v), p.w.push_back(0), p.m.push_back(m), p.h.push_back(h);
  }
  return p;
}

TEST(ProjectedKernel, NormalisedAndMatchesDirectIntegral) {
  const ProjectedKernel k(kernels::KernelKind::cubic);
  EXPECT_DOUBLE_EQ(k.F(2.0), ProjectedKernel::F_max);
  // Y against Simpson integration of W: the table is linear on 2049 nodes over [0, 2], whose
  // interpolation error (dq^2/8 |Y''| ~ 1e-7 Y(0)) sets the tolerance.
  for (double s : {0.0, 0.3, 0.99, 1.0, 1.5, 1.9})
    EXPECT_NEAR(k.Y(s), sigma_cubic(s), 1e-6 * sigma_cubic(0)) << "s = " << s;
  // G table (bilinear on 513 x 513) against direct quadrature of F along the line: 1e-6 of F_max
  // is a few times the bilinear error estimate (dd^2 + du^2)/8 |G''|.
  for (double d : {0.01, 0.37, 1.0, 1.73, 1.99})
    for (double t : {-3.0, -0.5, 0.05, 0.8, 1.2, 5.0})
      EXPECT_NEAR(k.G(d, t), k.G_quadrature(d, t), 1e-6 * ProjectedKernel::F_max)
          << "d = " << d << ", t = " << t;
}

// Largest |pixel - reference| over the pixels the particle reaches, relative to the central
// column density, for one particle of smoothing length h on an n^2 image of [-1, 1]^2.
// Reference: the pixel average of m/h^2 Sigma_1(r/h) by a composite rule, 4x4 sub-cells with 4x4
// Gauss points each (the kernel's kinks at r = h, 2h make a single Gauss rule inaccurate).
double single_particle_error(double h, int n, ColumnMethod method = ColumnMethod::direct) {
  const double m = 2.0, cu = 0.013, cv = -0.021;
  const SphSample p = particles({{cu, cv, m, h}});
  PlaneSpec s;
  s.nx = s.ny = n;
  const Map2D map = column_sum(p, p.m, s, ProjectedKernel(kernels::KernelKind::cubic), method);
  const double gx[4] = {-0.8611363115940526, -0.33998104358485626, 0.33998104358485626,
                        0.8611363115940526};
  const double gw[4] = {0.34785484513745385, 0.6521451548625461, 0.6521451548625461,
                        0.34785484513745385};
  const double peak = m / (h * h) * sigma_cubic(0);
  const int reach = int(2 * h / map.dx()) + 2, stride = 1 + reach / 5;
  const int ic = int((cu + 1) / map.dx()), jc = int((cv + 1) / map.dy());
  double worst = 0;
  for (int j = std::max(0, jc - reach); j <= std::min(n - 1, jc + reach); j += stride)
    for (int i = std::max(0, ic - reach); i <= std::min(n - 1, ic + reach); i += stride) {
      double ref = 0;
      for (int sa = 0; sa < 4; ++sa)
        for (int sb = 0; sb < 4; ++sb)
          for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) {
              const double x = -1 + (i + (sa + 0.5 + 0.5 * gx[a]) / 4) * map.dx() - cu;
              const double y = -1 + (j + (sb + 0.5 + 0.5 * gx[b]) / 4) * map.dy() - cv;
              ref += gw[a] * gw[b] / 64 * m / (h * h) * sigma_cubic(std::hypot(x, y) / h);
            }
      worst = std::max(worst, std::abs(map.at(i, j) - ref));
    }
  return worst / peak;
}

TEST(Column, SingleParticleMatchesAnalyticProfile) {
  // The direct deposit (every particle on the image's own pixels), branch by branch.
  // Corrected-midpoint branch (h = 19 and 7 px): error O((pixel/h)^4) plus the rescaling to the
  // exact mass; measured 6e-7 and 1.9e-5 of the peak, bounds with a margin of ~2.5.
  EXPECT_LT(single_particle_error(0.3, 128), 2e-6);
  EXPECT_LT(single_particle_error(0.11, 128), 5e-5);
  // 2x2 Gauss branch (h = 4 px): error (pixel/h)^4 / 4320 |d^4 Y|; measured 1.4e-5.
  EXPECT_LT(single_particle_error(0.0625, 128), 4e-5);
  // Exact-edge branch (h = 1 and 3 pixels): the G table's error (~5e-8 F_max per vertex) divided
  // by the pixel area in units of h^2, so it grows like (h / pixel)^2 up to the 3-pixel switch.
  EXPECT_LT(single_particle_error(0.03125, 64), 2e-6);
  EXPECT_LT(single_particle_error(0.09375, 64), 1e-5);
}

// The pyramid (default) against the same analytic pixel averages, for particles from 6 to 58
// pixels (levels 0..4; h = 0.9 covers more than the 8 x 8-pixel level it lands on, so one-sided
// stencils act at its borders). The prolongation is exact for quartic maps, so its error is
// O((pixel / h)^5) of the peak; measured 1.8e-5 (levels 0), 9e-5 / 3.1e-4 (h = 6.4 / 4.8 coarse
// pixels), 5.2e-4 (h = 0.9). Bound: 1e-3 of the particle's peak (the required accuracy, ~2x
// margin).
TEST(Column, PyramidSingleParticleError) {
  for (double h : {0.1, 0.11, 0.2, 0.3, 0.5, 0.9})
    EXPECT_LT(single_particle_error(h, 128, ColumnMethod::pyramid), 1e-3) << "h = " << h;
}

// A Plummer-like cluster (scale 0.15, mass 1, h = 1.2 (m / rho)^(1/3), so h spans ~1 .. 60
// pixels at 256^2) on [-1, 1]^2: the pyramid against the direct deposit over the whole image
// (an independent reference: direct uses no coarse levels and no prolongation).
TEST(Column, PyramidAgreesWithDirectOnACluster) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  SphSample p;
  const int n = 20000;
  const double a = 0.15;
  for (int i = 0; i < n; ++i) {
    const double X = 0.99 * U(rng) + 1e-12;
    const double r = a / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0);
    const double cz = 2 * U(rng) - 1, phi = 2 * M_PI * U(rng), sz = std::sqrt(1 - cz * cz);
    const double rho = 3.0 / (4 * M_PI * a * a * a) * std::pow(1 + r * r / (a * a), -2.5);
    p.u.push_back(r * sz * std::cos(phi)), p.v.push_back(r * sz * std::sin(phi));
    p.w.push_back(r * cz), p.m.push_back(1.0 / n), p.h.push_back(1.2 * std::cbrt(1.0 / n / rho));
  }
  PlaneSpec s;
  s.nx = s.ny = 256;
  const ProjectedKernel k(kernels::KernelKind::cubic);
  const Map2D d = column_sum(p, p.m, s, k, ColumnMethod::direct);
  const Map2D y = column_sum(p, p.m, s, k, ColumnMethod::pyramid);
  double peak = 0, worst = 0, worst_rel = 0;
  for (double x : d.v) peak = std::max(peak, x);
  for (std::size_t q = 0; q < d.v.size(); ++q) {
    worst = std::max(worst, std::abs(y.v[q] - d.v[q]));
    if (d.v[q] > 1e-3 * peak) worst_rel = std::max(worst_rel, std::abs(y.v[q] / d.v[q] - 1));
  }
  // Large particles carry little column density next to the dense core, so against the image
  // peak the difference is far below the single-particle bound: measured 1.8e-6; relative
  // difference on pixels above 1e-3 of the peak 2.7e-4 (halo pixels made of many large
  // particles). Bounds ~4x those. Both methods put exactly the same mass in the image.
  EXPECT_LT(worst / peak, 1e-5);
  EXPECT_LT(worst_rel, 1e-3);
  EXPECT_NEAR(y.integral(), d.integral(), 1e-12 * d.integral());
}

// Particles from far below to far above the pixel size, all with supports inside the image.
SphSample mixed_particles(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-0.5, 0.5), logh(std::log(1e-4), std::log(0.2));
  std::uniform_real_distribution<double> mass(0.5, 1.5);
  std::vector<std::array<double, 4>> v;
  for (int j = 0; j < n; ++j) v.push_back({pos(rng), pos(rng), mass(rng), std::exp(logh(rng))});
  return particles(v);
}

TEST(Column, MassConservedAtEveryResolution) {
  const SphSample p = mixed_particles(300, 7);
  double mass = 0;
  for (double m : p.m) mass += m;
  PlaneSpec s;  // [-1, 1]^2 contains every support (|u| + 2h <= 0.9)
  for (kernels::KernelKind kind : {kernels::KernelKind::cubic, kernels::KernelKind::wendland_c4}) {
    const ProjectedKernel k(kind);
    for (int n : {16, 64, 256, 1024, 2048}) {
      s.nx = s.ny = n;
      const Map2D map = column_sum(p, p.m, s, k);
      // Required: 1e-6 relative. The edge sums telescope, so only rounding remains.
      EXPECT_NEAR(map.integral(), mass, 1e-6 * mass) << n << "^2, kernel " << int(kind);
      for (double x : map.v) ASSERT_GT(x, -1e-9 * mass / map.dx() / map.dy());
    }
  }
}

TEST(Column, SubPixelParticleLandsOnOnePixelWithItsMass) {
  // Support radius 2h = 0.004 around (0.37, -0.62) lies inside one pixel of 2/64 = 0.031.
  const SphSample p = particles({{0.37, -0.62, 3.5, 0.002}});
  PlaneSpec s;
  s.nx = s.ny = 64;
  const Map2D map = column_sum(p, p.m, s, ProjectedKernel(kernels::KernelKind::cubic));
  const int i = int((0.37 + 1) / map.dx()), j = int((-0.62 + 1) / map.dy());
  EXPECT_NEAR(map.at(i, j) * map.dx() * map.dy(), 3.5, 1e-12 * 3.5);
  double others = 0;
  for (int b = 0; b < s.ny; ++b)
    for (int a = 0; a < s.nx; ++a)
      if (a != i || b != j) others += std::abs(map.at(a, b));
  EXPECT_EQ(others, 0.0);
}

TEST(Column, ParticleOnTheEdgeOrCornerKeepsHalfOrQuarter) {
  // By symmetry exactly 1/2 (on an edge) or 1/4 (on a corner) of the kernel lies in the image.
  PlaneSpec s;
  s.nx = 100, s.ny = 80;
  const ProjectedKernel k(kernels::KernelKind::quintic);
  const Map2D edge = column_sum(particles({{1.0, 0.1, 1.0, 0.1}}), {1.0}, s, k);
  EXPECT_NEAR(edge.integral(), 0.5, 1e-12);
  const Map2D corner = column_sum(particles({{-1.0, -1.0, 1.0, 0.3}}), {1.0}, s, k);
  EXPECT_NEAR(corner.integral(), 0.25, 1e-12);
}

TEST(Column, MassWeightedFieldOfUniformValueIsThatValue) {
  SphSample p = mixed_particles(200, 3);
  p.density = false;
  p.a.assign(p.u.size(), 4.25);
  p.rho.assign(p.u.size(), 1.0);
  PlaneSpec s;
  s.nx = s.ny = 96;
  const Map2D map = column_map(p, s, ProjectedKernel(kernels::KernelKind::cubic));
  const Map2D sigma = column_sum(p, p.m, s, ProjectedKernel(kernels::KernelKind::cubic));
  for (std::size_t q = 0; q < map.v.size(); ++q)
    if (sigma.v[q] > 1e-6) {
      ASSERT_NEAR(map.v[q], 4.25, 1e-9);
    }
}

TEST(Column, WeightedProjectionsOfTwoStackedParticles) {
  // Two particles on the same line of sight with the same h have the same projected kernel Y in
  // every pixel, so each weighted mean is exact and pixel-independent:
  //   mass-weighted    <A>_m   = (m1 A1 + m2 A2) / (m1 + m2),
  //   density-weighted <A>_rho = (m1 rho1 A1 + m2 rho2 A2) / (m1 rho1 + m2 rho2),
  //   density-weighted Density = (m1 rho1 + m2 rho2) / (m1 + m2).
  // Rounding of the two-term sums only: 1e-12 relative. (Direct deposit: the pyramid's limited
  // prolongation is not linear, so a ratio of two of its maps is exact only up to its limiter.)
  SphSample p = particles({{0.05, -0.02, 1.0, 0.3}, {0.05, -0.02, 3.0, 0.3}});
  p.w = {-0.2, 0.4};
  p.rho = {0.5, 8.0};
  PlaneSpec s;
  s.nx = s.ny = 64;
  const ProjectedKernel k(kernels::KernelKind::cubic);
  const Map2D sigma = column_sum(p, p.m, s, k, ColumnMethod::direct);
  const Map2D mean_rho = column_map(p, s, k, ColumnMethod::direct, ProjectionWeight::density);
  p.density = false;
  p.a = {2.0, -1.0};
  const Map2D by_mass = column_map(p, s, k, ColumnMethod::direct, ProjectionWeight::mass);
  const Map2D by_rho = column_map(p, s, k, ColumnMethod::direct, ProjectionWeight::density);
  const double am = (1.0 * 2.0 + 3.0 * -1.0) / 4.0;                       // -0.25
  const double ar = (1.0 * 0.5 * 2.0 + 3.0 * 8.0 * -1.0) / (0.5 + 24.0);  // -0.9388
  const double rm = (1.0 * 0.5 + 3.0 * 8.0) / 4.0;                        // 6.125
  int covered = 0;
  for (std::size_t q = 0; q < sigma.v.size(); ++q) {
    if (!(sigma.v[q] > 1e-9 * 4.0)) continue;
    ++covered;
    ASSERT_NEAR(by_mass.v[q], am, 1e-12 * std::abs(am)) << q;
    ASSERT_NEAR(by_rho.v[q], ar, 1e-12 * std::abs(ar)) << q;
    ASSERT_NEAR(mean_rho.v[q], rm, 1e-12 * rm) << q;
  }
  EXPECT_GT(covered, 100);  // the particles cover ~12^2 pixels of the 64^2 image
  // Without Density the density weighting cannot be formed: a clear error, not a wrong map.
  p.rho.clear();
  EXPECT_THROW(column_map(p, s, k, ColumnMethod::direct, ProjectionWeight::density), InputError);
}

TEST(Column, DensityWeightedFieldOfUniformValueIsThatValue) {
  SphSample p = mixed_particles(200, 3);
  p.density = false;
  p.a.assign(p.u.size(), 4.25);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.01, 100.0);
  p.rho.resize(p.u.size());
  for (double& r : p.rho) r = U(rng);
  PlaneSpec s;
  s.nx = s.ny = 96;
  const ProjectedKernel k(kernels::KernelKind::cubic);
  const Map2D map = column_map(p, s, k, ColumnMethod::pyramid, ProjectionWeight::density);
  const Map2D sigma = column_sum(p, p.m, s, k);
  for (std::size_t q = 0; q < map.v.size(); ++q)
    if (sigma.v[q] > 1e-6) {
      ASSERT_NEAR(map.v[q], 4.25, 1e-9);
    }
}

TEST(Column, WeightedMeansStayWithinTheFieldRange) {
  // A mean with non-negative weights lies in [min A, max A]; the pyramid (large particles on
  // coarse levels) must not push edge pixels outside it, for both weightings.
  SphSample p = mixed_particles(300, 11);
  p.density = false;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.5, 2.0);
  p.a.resize(p.u.size()), p.rho.resize(p.u.size());
  for (std::size_t j = 0; j < p.a.size(); ++j) p.a[j] = U(rng), p.rho[j] = U(rng);
  PlaneSpec s;
  s.nx = s.ny = 128;
  const ProjectedKernel k(kernels::KernelKind::cubic);
  for (ProjectionWeight w : {ProjectionWeight::mass, ProjectionWeight::density}) {
    const Map2D map = column_map(p, s, k, ColumnMethod::pyramid, w);
    for (double v : map.v) ASSERT_TRUE(v == 0.0 || (v >= 0.5 && v <= 2.0)) << v;
  }
}

}  // namespace
}  // namespace orbita::maps
