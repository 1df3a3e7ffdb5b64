// The grad-h term makes the softened gravity exactly conservative for adaptive smoothing lengths:
// with h_i solved from h = eta (m / rho)^(1/3), the acceleration including zeta must equal
// -(1/m_k) dE/dx_k of E = 1/2 sum_i m_i phi_i (Price & Monaghan 2007, eqs. 24-28). Checked against
// central finite differences of E, re-solving every h for each displaced configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "orbita/gravity/gravity.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

using K = kernels::CubicKernel;
using W = kernels::Kernel<K, 3>;
using Grav = kernels::SoftenedGravity<K>;

double dist(const test::Gas& g, std::size_t i, std::size_t j) {
  const double dx = g.x[i] - g.x[j], dy = g.y[i] - g.y[j], dz = g.z[i] - g.z[j];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Solves h_i = eta (m_i / rho_i(h_i))^(1/3) by Newton iteration (all pairs, N is small), then
// fills zeta_i / Omega_i. Converged to 1e-15 relative so finite differences of E see no h noise.
void solve_h(test::Gas& g) {
  const std::size_t n = g.size();
  g.zeta.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double h = g.h[i];
    for (int it = 0; it < 100; ++it) {
      double rho = 0, drho = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const double r = dist(g, i, j);
        rho += g.m[j] * W::W(r, h), drho += g.m[j] * W::dWdh(r, h);
      }
      const double target = g.m[i] * std::pow(test::kEta / h, 3);
      const double f = rho - target, df = drho + 3 * target / h;
      const double hn = std::clamp(h - f / df, 0.5 * h, 2 * h);
      const bool done = std::abs(hn - h) < 1e-15 * h;
      h = hn;
      if (done) break;
    }
    g.h[i] = h;
  }
  for (std::size_t i = 0; i < n; ++i) {
    double rho = 0, drho = 0, dphi = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double r = dist(g, i, j);
      rho += g.m[j] * W::W(r, g.h[i]), drho += g.m[j] * W::dWdh(r, g.h[i]);
      dphi += g.m[j] * Grav::dphidh(r, g.h[i]);  // d(-phi)/dh
    }
    const double dhdrho = -g.h[i] / (3 * rho);
    const double omega = 1 - dhdrho * drho;
    const double zeta = -dhdrho * dphi;  // (dh/drho) sum m d(phi)/dh, phi the potential
    g.zeta[i] = zeta / omega;
  }
}

double energy(test::Gas g) {
  solve_h(g);
  TreeOptions o;
  o.theta = 0.0;
  return potential_energy(g.view(), o);
}

TEST(GradH, ForceIsMinusEnergyGradientWithAdaptiveH) {
  test::Gas g = test::plummer(300, 1.0, 1.0, 9);  // h varies by > 10x across a Plummer sphere
  solve_h(g);
  TreeOptions o;
  const GasView v = GasView::of(g.x, g.y, g.z, g.m, g.h, &g.zeta);
  std::vector<double> ax, ay, az, bx, by, bz;
  direct_accelerations(v, o, ax, ay, az);
  direct_accelerations(g.view(), o, bx, by, bz);  // same h, no grad-h term
  // Central differences with step 1e-4 h: truncation ~ (1e-4)^2 ~ 1e-8 relative, rounding of E
  // (~1e-16 |E| / 1e-4 h) ~ 1e-10: 1e-5 of |a| is a safe bound. Without zeta the error is the
  // size of the grad-h term itself (percent level), which the second check demonstrates.
  double worst_with = 0, worst_without = 0;
  for (const std::size_t k : {0u, 17u, 123u, 299u}) {
    const double d = 1e-4 * g.h[k];
    double fd[3];
    for (int a = 0; a < 3; ++a) {
      test::Gas p = g, m = g;
      std::vector<double>& cp = a == 0 ? p.x : (a == 1 ? p.y : p.z);
      std::vector<double>& cm = a == 0 ? m.x : (a == 1 ? m.y : m.z);
      cp[k] += d, cm[k] -= d;
      fd[a] = -(energy(p) - energy(m)) / (2 * d) / g.m[k];
    }
    const double na = std::sqrt(fd[0] * fd[0] + fd[1] * fd[1] + fd[2] * fd[2]);
    const double e_with = std::hypot(ax[k] - fd[0], ay[k] - fd[1], az[k] - fd[2]) / na;
    const double e_without = std::hypot(bx[k] - fd[0], by[k] - fd[1], bz[k] - fd[2]) / na;
    worst_with = std::max(worst_with, e_with);
    worst_without = std::max(worst_without, e_without);
  }
  std::printf("grad-h: |a - (-dE/dx)/m| / |a| = %.2e with zeta, %.2e without\n", worst_with,
              worst_without);
  EXPECT_LT(worst_with, 1e-5);
  EXPECT_GT(worst_without, 1e-3);
}

TEST(GradH, DirectSummationConservesMomentumExactly) {
  // Pair terms are antisymmetric, including the grad-h term: sum m a vanishes to rounding.
  test::Gas g = test::plummer(300, 1.0, 1.0, 4);
  solve_h(g);
  std::vector<double> ax, ay, az;
  direct_accelerations(GasView::of(g.x, g.y, g.z, g.m, g.h, &g.zeta), TreeOptions{}, ax, ay, az);
  double p[3] = {0, 0, 0}, norm = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    p[0] += g.m[i] * ax[i], p[1] += g.m[i] * ay[i], p[2] += g.m[i] * az[i];
    norm += g.m[i] * std::sqrt(ax[i] * ax[i] + ay[i] * ay[i] + az[i] * az[i]);
  }
  EXPECT_LT(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) / norm, 1e-14);
}

TEST(GradH, TreeWithZetaMatchesDirectWithZeta) {
  // Kernel pairs (where zeta acts) are always summed exactly by the tree (opening criterion (2)),
  // so the grad-h part adds no tree error: same tolerance as the plain tree test.
  test::Gas g = test::plummer(2000, 1.0, 1.0, 8);
  solve_h(g);
  const GasView v = GasView::of(g.x, g.y, g.z, g.m, g.h, &g.zeta);
  std::vector<double> ax, ay, az, bx, by, bz;
  direct_accelerations(v, TreeOptions{}, ax, ay, az);
  tree_accelerations(v, TreeOptions{}, bx, by, bz);
  EXPECT_LT(test::quantile(test::relative_errors(bx, by, bz, ax, ay, az), 0.5), 1e-3);
}

}  // namespace
}  // namespace orbita::gravity
