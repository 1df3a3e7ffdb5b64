// Kernel tests: normalisation, compact support, derivatives against finite differences, and the
// softened-gravity shapes against independent quadrature and their Newtonian far field.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "orbita/core/errors.hpp"
#include "orbita/core/vec3.hpp"
#include "orbita/kernels/kernels.hpp"

namespace orbita::sph {
namespace {

// Composite 5-point Gauss-Legendre on [a, b] with n panels: exact for polynomials up to degree 9
// on every panel, and every kernel break (multiples of 0.5) falls on a panel edge for n = 50 per
// unit length, so the only error left for the polynomial kernels is round-off (~1e-15); for the
// Gaussian the error is below 1e-14 at this resolution.
template <class F>
double integrate(F&& f, double a, double b, int n) {
  static constexpr std::array<double, 5> x{0.0, -0.5384693101056831, 0.5384693101056831,
                                           -0.9061798459386640, 0.9061798459386640};
  static constexpr std::array<double, 5> w{0.5688888888888889, 0.4786286704993665,
                                           0.4786286704993665, 0.2369268850561891,
                                           0.2369268850561891};
  const double d = (b - a) / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = a + (i + 0.5) * d;
    for (int k = 0; k < 5; ++k) s += w[k] * f(c + 0.5 * d * x[k]);
  }
  return 0.5 * d * s;
}

template <class K>
class KernelTest : public ::testing::Test {};

using AllKernels =
    ::testing::Types<kernels::CubicKernel, kernels::GaussianKernel, kernels::QuarticKernel,
                     kernels::QuinticKernel, kernels::WendlandC2Kernel, kernels::WendlandC4Kernel,
                     kernels::WendlandC6Kernel>;
TYPED_TEST_SUITE(KernelTest, AllKernels);

int panels(double R) {
  return static_cast<int>(std::lround(R * 100));
}

TYPED_TEST(KernelTest, NormalisedInOneTwoThreeDimensions) {
  using K = TypeParam;
  constexpr double R = K::radius;
  // Bound 1e-6; with exact sigma the error is round-off, so 1e-6 catches any wrong
  // constant (they differ by factors of order unity).
  const double i1 =
      2.0 * integrate([](double q) { return kernels::Kernel<K, 1>::W(q, 1.0); }, 0, R, panels(R));
  const double i2 =
      2.0 * std::numbers::pi *
      integrate([](double q) { return q * kernels::Kernel<K, 2>::W(q, 1.0); }, 0, R, panels(R));
  const double i3 =
      4.0 * std::numbers::pi *
      integrate([](double q) { return q * q * kernels::Kernel<K, 3>::W(q, 1.0); }, 0, R, panels(R));
  EXPECT_NEAR(i1, 1.0, 1e-6);
  EXPECT_NEAR(i2, 1.0, 1e-6);
  EXPECT_NEAR(i3, 1.0, 1e-6);
  // Also with h != 1 (the h^-d scaling).
  const double h = 0.37;
  const double i3h = 4.0 * std::numbers::pi *
                     integrate([h](double r) { return r * r * kernels::Kernel<K, 3>::W(r, h); }, 0,
                               R * h, panels(R));
  EXPECT_NEAR(i3h, 1.0, 1e-6);
}

TYPED_TEST(KernelTest, CompactSupportAndPositiveInside) {
  using K = TypeParam;
  constexpr double R = K::radius;
  EXPECT_EQ(K::f(R), 0.0);
  EXPECT_EQ(K::f(R * 1.01), 0.0);
  EXPECT_EQ(K::df(R * 1.5), 0.0);
  EXPECT_EQ((kernels::Kernel<K, 3>::W(R * 0.2 + 1e-12, 0.2)), 0.0);
  // Positive inside the support; within 5 % of its edge to the round-off of the expanded
  // polynomial only: there the true value (Wendland C6 at q = 1.99: ~1e-17 f(0)) is below the
  // absolute error of evaluating a degree-11 polynomial in q, ~1e-13 f(0), and without FMA
  // contraction (-O1, or no -march=native) the computed value can be -4e-14 f(0).
  const double round_off = 1e-12 * K::f(0.0);
  for (double q = 0.0; q < R - 1e-3; q += 0.01) {
    EXPECT_GT(K::f(q), q < 0.95 * R ? 0.0 : -round_off) << "q = " << q;
    EXPECT_LE(K::df(q), 1e-14) << "shape must be monotonically decreasing, q = " << q;
  }
  EXPECT_DOUBLE_EQ(K::f(0.0), K::f(1e-9));  // smooth (no cusp) at the centre
}

TYPED_TEST(KernelTest, CombinedValueAndDerivativeAgree) {
  using K = TypeParam;
  for (double q = 0.0; q < K::radius * 1.1; q += 0.013) {
    double f, df;
    K::f_df(q, f, df);
    EXPECT_NEAR(f, K::f(q), 1e-13 * (1 + std::abs(K::f(0.0))));
    EXPECT_NEAR(df, K::df(q), 1e-12 * (1 + std::abs(K::f(0.0))));
  }
}

TYPED_TEST(KernelTest, LectureCubicIsExact) {
  using K = TypeParam;
  if constexpr (K::kind == kernels::KernelKind::cubic) {
    for (double q : {0.0, 0.3, 0.99, 1.0, 1.4, 1.99}) {
      const double want = q < 1 ? (1 - 1.5 * q * q + 0.75 * q * q * q) / std::numbers::pi
                                : 0.25 * std::pow(2 - q, 3) / std::numbers::pi;
      EXPECT_NEAR((kernels::Kernel<K, 3>::W(q, 1.0)), want, 1e-15);
    }
  }
}

TYPED_TEST(KernelTest, GradientMatchesFiniteDifferences) {
  using K = TypeParam;
  using W3 = kernels::Kernel<K, 3>;
  const double h = 0.8;
  // Central differences with step e have error ~ e^2 W''' ~ 1e-10 and round-off ~ 1e-16/e;
  // 1e-7 relative to the kernel's peak gradient scale is comfortably above both.
  const double e = 1e-5;
  const double scale = std::abs(W3::dWdr(0.7 * h, h)) + 1e-3;
  for (double r = 0.01; r < K::radius * h; r += 0.037) {
    const Vec3 dx = Vec3(0.3, -0.5, 0.81).normalized() * r;
    const Vec3 g = W3::gradW(dx, dx.norm(), h);
    for (int c = 0; c < 3; ++c) {
      Vec3 p = dx, m = dx;
      p[c] += e;
      m[c] -= e;
      const double fd = (W3::W(p.norm(), h) - W3::W(m.norm(), h)) / (2 * e);
      EXPECT_NEAR(g[c], fd, 1e-7 * scale) << "r = " << r << " component " << c;
    }
    const double fdr = (W3::W(r + e, h) - W3::W(r - e, h)) / (2 * e);
    EXPECT_NEAR(W3::dWdr(r, h), fdr, 1e-7 * scale);
  }
  // The gradient factor is finite at the origin (no division by r).
  EXPECT_TRUE(std::isfinite(W3::grad_factor(0.0, h)));
}

TYPED_TEST(KernelTest, DerivativeWithRespectToHMatchesFiniteDifferences) {
  using K = TypeParam;
  const double e = 1e-6;
  for (double r = 0.0; r < K::radius; r += 0.05) {
    const double h = 1.1;
    auto check = [&](auto w) {
      using W = decltype(w);
      const double fd = (W::W(r, h + e) - W::W(r, h - e)) / (2 * e);
      EXPECT_NEAR(W::dWdh(r, h), fd, 1e-7) << "dim " << W::dim << " r = " << r;
    };
    check(kernels::Kernel<K, 1>{});
    check(kernels::Kernel<K, 2>{});
    check(kernels::Kernel<K, 3>{});
  }
}

TYPED_TEST(KernelTest, SoftenedForceIsMinusPotentialGradient) {
  using K = TypeParam;
  using G = kernels::SoftenedGravity<K>;
  const double h = 0.6;
  const double e = 1e-6;
  for (double r = 0.02; r < 1.5 * K::radius * h; r += 0.029) {
    // Attractive acceleration magnitude = dPhi/dr. Tolerance as for the kernel gradient.
    const double fd = (G::potential(r + e, h) - G::potential(r - e, h)) / (2 * e);
    EXPECT_NEAR(G::force(r, h), fd, 1e-6 * std::max(1.0, G::force(r, h))) << "r = " << r;
    EXPECT_NEAR(G::force_over_r(r, h) * r, G::force(r, h), 1e-12 * G::force(r, h));
  }
  // At the centre: finite potential and the uniform-core limit g/q -> 4 pi sigma3 f(0)/3.
  EXPECT_TRUE(std::isfinite(G::potential(0.0, h)));
  EXPECT_NEAR(K::grav_force_over_q(0.0), 4.0 * std::numbers::pi * K::sigma[2] * K::f(0.0) / 3.0,
              1e-12);
}

TYPED_TEST(KernelTest, SoftenedForceMatchesEnclosedMassQuadrature) {
  using K = TypeParam;
  // g(q) = M(q)/q^2 with M from independent quadrature of the normalised 3D kernel.
  for (double q = 0.1; q < K::radius; q += 0.1) {
    const double M = 4.0 * std::numbers::pi * K::sigma[2] *
                     integrate([](double x) { return x * x * K::f(x); }, 0.0, q,
                               static_cast<int>(std::lround(q * 100)));
    EXPECT_NEAR(K::grav_force(q), M / (q * q), 1e-10) << "q = " << q;
  }
}

TYPED_TEST(KernelTest, NewtonianOutsideSupportAndContinuousAtIt) {
  using K = TypeParam;
  using G = kernels::SoftenedGravity<K>;
  const double h = 0.25;
  for (double r : {K::radius * h, K::radius * h * 1.0001, 1.0, 10.0}) {
    EXPECT_DOUBLE_EQ(G::potential(r, h), -1.0 / r);
    EXPECT_DOUBLE_EQ(G::force(r, h), 1.0 / (r * r));
    EXPECT_EQ(G::dphidh(r, h), 0.0);
  }
  // Just inside the support the softened values meet the Newtonian ones: M(R) = 1 and the
  // potential constant are consistent. 1e-9 allows for the O(1e-7) step to the boundary.
  const double R = K::radius;
  const double q = R * (1 - 1e-10);
  EXPECT_NEAR(K::grav_force(q) * q * q, 1.0, 1e-8);
  EXPECT_NEAR(K::grav_potential(q) * q, 1.0, 1e-8);
}

TYPED_TEST(KernelTest, GravityDphiDhMatchesFiniteDifferences) {
  using K = TypeParam;
  using G = kernels::SoftenedGravity<K>;
  const double e = 1e-6;
  const double h = 0.9;
  for (double r = 0.0; r < K::radius * h * 1.2; r += 0.07) {
    // phi(r/h)/h = -potential
    const double fd = (-G::potential(r, h + e) + G::potential(r, h - e)) / (2 * e);
    EXPECT_NEAR(G::dphidh(r, h), fd, 1e-7) << "r = " << r;
  }
}

TEST(KernelDispatch, NamesRoundTripAndDispatchPicksTheKernel) {
  for (const auto& [name, kind] : kernels::kernel_names) {
    EXPECT_EQ(kernels::parse_kernel(name), kind);
    EXPECT_EQ(kernels::kernel_name(kind), name);
    const std::string_view dispatched =
        kernels::with_kernel(kind, [](auto k) { return decltype(k)::name; });
    EXPECT_EQ(dispatched, name);
    const kernels::KernelKind k2 =
        kernels::with_kernel(kind, [](auto k) { return decltype(k)::kind; });
    EXPECT_EQ(k2, kind);
  }
  EXPECT_THROW(kernels::parse_kernel("cubik"), InputError);
}

}  // namespace
}  // namespace orbita::sph
