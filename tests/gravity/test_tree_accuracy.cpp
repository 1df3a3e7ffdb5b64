// Tree vs direct summation on a 10^4-particle Plummer sphere with kernel softening.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

struct Reference {
  test::Gas gas = test::plummer(10000, 1.0, 1.0, 42);
  std::vector<double> ax, ay, az, phi;
  Reference() { direct_accelerations(gas.view(), TreeOptions{}, ax, ay, az, &phi); }
};

const Reference& reference() {
  static const Reference r;  // direct summation is the expensive part; computed once
  return r;
}

struct Errors {
  double median, p99, momentum;
};

Errors tree_errors(double theta) {
  const Reference& ref = reference();
  TreeOptions o;
  o.theta = theta;
  std::vector<double> ax, ay, az, phi;
  tree_accelerations(ref.gas.view(), o, ax, ay, az, &phi);
  const auto e = test::relative_errors(ax, ay, az, ref.ax, ref.ay, ref.az);
  // Momentum drift: |sum m a| relative to sum m |a|.
  double px = 0, py = 0, pz = 0, norm = 0;
  for (std::size_t i = 0; i < ax.size(); ++i) {
    const double m = ref.gas.m[i];
    px += m * ax[i], py += m * ay[i], pz += m * az[i];
    norm += m * std::sqrt(ax[i] * ax[i] + ay[i] * ay[i] + az[i] * az[i]);
  }
  const Errors r{test::quantile(e, 0.5), test::quantile(e, 0.99),
                 std::sqrt(px * px + py * py + pz * pz) / norm};
  std::printf("theta %.2f: median %.2e, 99%% %.2e, |sum m a|/sum m|a| %.2e\n", theta, r.median,
              r.p99, r.momentum);
  return r;
}

TEST(TreeAccuracy, DefaultThetaMeetsMedianTolerance) {
  // Acceptance bound: median relative force error <= 1e-3 at the default theta.
  const Errors e = tree_errors(TreeOptions{}.theta);
  EXPECT_LE(e.median, 1e-3);
  EXPECT_LE(e.p99, 1e-2);
  // Tree forces are not pairwise antisymmetric, so sum m a != 0: it is a sum of N force errors
  // of random sign, ~ median error / sqrt(N) ~ 1e-5 of sum m |a| (measured 2e-5 at theta 0.6);
  // 1e-4 is the stated bound. Direct summation conserves it to rounding (ThetaZero test).
  EXPECT_LE(e.momentum, 1e-4);
}

TEST(TreeAccuracy, ErrorDecreasesAsThetaTightens) {
  double prev_median = 1.0, prev_p99 = 1.0;
  for (const double theta : {0.9, 0.7, 0.5, 0.3}) {
    const Errors e = tree_errors(theta);
    EXPECT_LT(e.median, prev_median) << "theta " << theta;
    EXPECT_LT(e.p99, prev_p99) << "theta " << theta;
    prev_median = e.median, prev_p99 = e.p99;
  }
}

TEST(TreeAccuracy, ThetaZeroIsDirectSummation) {
  // theta = 0 opens every node, so the tree sums exactly the pairs of direct summation, in a
  // different order: agreement to rounding (1e-12 relative, 10^4 terms of ~1e-16 each).
  const Errors e = tree_errors(0.0);
  EXPECT_LE(e.median, 1e-12);
  EXPECT_LE(e.p99, 1e-11);
  EXPECT_LE(e.momentum, 1e-14);
}

}  // namespace
}  // namespace orbita::gravity
