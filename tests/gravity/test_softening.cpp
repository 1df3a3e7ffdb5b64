// Kernel-softened potential of a single particle against the closed forms, and exact Newtonian
// behaviour outside the kernel support, through the public direct and tree entry points.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbita/gravity/gravity.hpp"
#include "orbita/gravity/kernel_table.hpp"
#include "orbita/kernels/kernels.hpp"

namespace orbita::gravity {
namespace {

// M4 cubic spline (support 2h) softening, derived by integrating the kernel (Price & Monaghan
// 2007, appendix A): potential phi(r,h) per unit mass and its radial derivative.
double cubic_phi(double r, double h) {
  const double q = r / h;
  if (q < 1) return (2.0 / 3 * q * q - 0.3 * std::pow(q, 4) + 0.1 * std::pow(q, 5) - 1.4) / h;
  if (q < 2)
    return (4.0 / 3 * q * q - q * q * q + 0.3 * std::pow(q, 4) - std::pow(q, 5) / 30 - 1.6 +
            1.0 / (15 * q)) /
           h;
  return -1.0 / r;
}
double cubic_dphidr(double r, double h) {
  const double q = r / h;
  if (q < 1) return (4.0 / 3 * q - 1.2 * q * q * q + 0.5 * std::pow(q, 4)) / (h * h);
  if (q < 2)
    return (8.0 / 3 * q - 3 * q * q + 1.2 * q * q * q - std::pow(q, 4) / 6 - 1.0 / (15 * q * q)) /
           (h * h);
  return 1.0 / (r * r);
}

// One source of mass m and softening h at the origin; targets on the x axis with the same h, so
// the symmetrised pair potential is the single-particle one.
struct Probe {
  std::vector<double> x, y, z, m, h;
  std::vector<double> ax, ay, az, phi;
};

Probe probe(const std::vector<double>& radii, double mass, double h, Softening soft,
            kernels::KernelKind kernel, bool use_tree) {
  Probe p;
  const std::vector<double> sx{0.0}, sy{0.0}, sz{0.0}, sm{mass}, sh{h};
  p.x = radii;
  p.y.assign(radii.size(), 0.0), p.z.assign(radii.size(), 0.0);
  p.m.assign(radii.size(), 0.0), p.h.assign(radii.size(), h);
  const GasView src = GasView::of(sx, sy, sz, sm, sh), tgt = GasView::of(p.x, p.y, p.z, p.m, p.h);
  TreeOptions o;
  o.softening = soft, o.kernel = kernel, o.G = 2.0;
  const GasOutput out = GasOutput::of(radii.size(), p.ax, p.ay, p.az, &p.phi);
  if (use_tree)
    Tree(src, o).accelerations(tgt, out);
  else
    direct_accelerations(src, tgt, o, out);
  return p;
}

TEST(KernelSoftening, CubicMatchesAnalyticFormAndIsNewtonianOutside) {
  const double h = 0.3, m = 1.7, G = 2.0;
  std::vector<double> r;
  for (double q = 0.05; q < 3.0; q += 0.05) r.push_back(q * h);
  for (const bool tree : {false, true}) {
    const Probe p = probe(r, m, h, Softening::kernel, kernels::KernelKind::cubic, tree);
    for (std::size_t i = 0; i < r.size(); ++i) {
      // Close pairs are evaluated from the Hermite table (error < 5e-12 in units of the shape
      // functions, KernelTable test below), so the scale is G m / h and G m / h^2.
      EXPECT_NEAR(p.phi[i], G * m * cubic_phi(r[i], h), 1e-11 * G * m / h) << r[i];
      EXPECT_NEAR(p.ax[i], -G * m * cubic_dphidr(r[i], h), 1e-11 * G * m / (h * h)) << r[i];
      EXPECT_EQ(p.ay[i], 0.0);
      // Exactly Newtonian beyond the support, to rounding: 1/r comes from an iterated rsqrt with
      // 2.5e-16 relative error, which the force cubes: 1e-15 is about 5 ulp.
      if (r[i] >= 2 * h) {
        EXPECT_NEAR(p.phi[i], -G * m / r[i], 1e-15 * G * m / r[i]);
        EXPECT_NEAR(p.ax[i], -G * m / (r[i] * r[i]), 1e-15 * G * m / (r[i] * r[i]));
      }
    }
  }
}

TEST(KernelSoftening, SelfPotentialIsKernelCentralValue) {
  // A target on top of the source: no force, potential G m phi(0,h) = -1.4 G m / h (cubic).
  const Probe p = probe({0.0}, 1.0, 0.5, Softening::kernel, kernels::KernelKind::cubic, false);
  EXPECT_EQ(p.ax[0], 0.0);
  EXPECT_NEAR(p.phi[0], 2.0 * -1.4 / 0.5, 1e-14);
}

TEST(KernelSoftening, EveryKernelForceIsMinusPotentialGradient) {
  // For all kernels: -dphi/dr by central differences matches the force (step 1e-5 h: truncation
  // ~1e-10, rounding ~1e-11 relative; 1e-7 leaves margin at the piece boundaries where the third
  // derivative jumps), and the potential is continuous and Newtonian at and beyond the support.
  for (const auto& [name, kind] : kernels::kernel_names) {
    const double h = 0.7, d = 1e-5 * h;
    const double R = kernels::with_kernel(kind, [](auto k) { return decltype(k)::radius; });
    std::vector<double> r;
    for (double q = 0.037; q < R + 1; q += 0.1) r.push_back(q * h);
    std::vector<double> rp = r, rm = r;
    for (auto& v : rp) v += d;
    for (auto& v : rm) v -= d;
    const Probe p = probe(r, 1.0, h, Softening::kernel, kind, false);
    const Probe pp = probe(rp, 1.0, h, Softening::kernel, kind, false);
    const Probe pm = probe(rm, 1.0, h, Softening::kernel, kind, false);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double fd = -(pp.phi[i] - pm.phi[i]) / (2 * d);  // = a_x on the +x axis
      EXPECT_NEAR(p.ax[i], fd, 1e-7 * std::abs(fd)) << name << " r/h " << r[i] / h;
      if (r[i] >= R * h) {
        EXPECT_NEAR(p.phi[i], -2.0 / r[i], 1e-15 * 2.0 / r[i]) << name;  // see above
      }
      // Softening never deepens the potential below the point-mass value.
      EXPECT_GE(p.phi[i], -2.0 / r[i] * (1 + 1e-15)) << name;
    }
  }
}

TEST(KernelTable, MatchesExactShapes) {
  // Hermite interpolation with exact node slopes, dq = 1/512: error <= dq^4/384 max|y^(4)|, at
  // most 5e-12 (Wendland C6); bound 1e-11 in shape units (values ~1). Exact to rounding at the
  // grid nodes; Newtonian beyond the support.
  for (const auto& [name, kind] : kernels::kernel_names) {
    kernels::with_kernel(kind, [&, name = name](auto k) {
      using K = decltype(k);
      const KernelTable t = KernelTable::make<K>();
      for (double q = 1e-4; q < K::radius + 0.5; q += 1.37e-3) {
        double p, g;  // h = 1, r = q
        table_eval(t.pot.data(), t.force.data(), t.last, t.radius, q, 1.0, 1 / q, p, g);
        EXPECT_NEAR(p, K::grav_potential(q), 1e-11) << name << " q " << q;
        EXPECT_NEAR(g, K::grav_force(q), 1e-11) << name << " q " << q;
      }
      for (int node = 0; node < 50; ++node) {
        const double q = node * 7.0 / KernelTable::kPerUnit;
        double p, g;
        table_eval(t.pot.data(), t.force.data(), t.last, t.radius, q, 1.0, 1 / q, p, g);
        if (q < K::radius) {
          EXPECT_NEAR(p, K::grav_potential(q), 4e-16 * K::grav_potential(0.0)) << name;
        }
      }
    });
  }
}

TEST(KernelSoftening, ZeroSmoothingLengthPairIsHalfNewtonian) {
  // Source with h = 0 (a point-like gas particle), target with h: the symmetrised pair is the
  // mean of the kernel form (target's h) and plain 1/r (source's h = 0).
  const double h = 0.4, r = 0.3;
  const std::vector<double> sx{0.0}, sy{0.0}, sz{0.0}, sm{1.0}, sh{0.0};
  const std::vector<double> tx{r}, ty{0.0}, tz{0.0}, tm{1.0}, th{h};
  std::vector<double> ax, ay, az, phi;
  direct_accelerations(GasView::of(sx, sy, sz, sm, sh), GasView::of(tx, ty, tz, tm, th),
                       TreeOptions{}, GasOutput::of(1, ax, ay, az, &phi));
  EXPECT_NEAR(phi[0], 0.5 * (cubic_phi(r, h) - 1 / r), 1e-11 / h);
  EXPECT_NEAR(ax[0], -0.5 * (cubic_dphidr(r, h) + 1 / (r * r)), 1e-11 / (h * h));
}

TEST(KernelSoftening, NewtonianOptionIsPlainInverseSquare) {
  const Probe p =
      probe({0.0, 0.01, 1.0}, 1.0, 0.5, Softening::newtonian, kernels::KernelKind::cubic, true);
  EXPECT_EQ(p.phi[0], 0.0);  // r = 0 skipped
  EXPECT_NEAR(p.ax[1], -2.0 / 1e-4, 1e-10);
  EXPECT_NEAR(p.phi[2], -2.0, 1e-15);
}

}  // namespace
}  // namespace orbita::gravity
