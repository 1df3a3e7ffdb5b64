// Octree invariants, target subsets (halo layout), and input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "orbita/core/errors.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

TEST(TreeStructure, NodesHoldConsistentMultipolesAndBoxes) {
  const test::Gas g = test::plummer(3000, 2.0, 1.0, 3);
  TreeOptions o;
  o.leaf_size = 6;
  const Tree t(g.view(), o);
  const auto& nodes = t.nodes();
  std::vector<int> seen(g.size(), 0);
  for (const Node& nd : nodes) {
    double m = 0, c[3] = {0, 0, 0}, hmax = 0;
    for (std::uint32_t k = nd.begin; k < nd.end; ++k) {
      const double p[3] = {t.x(k), t.y(k), t.z(k)};
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(p[a], nd.lo[a]);
        EXPECT_LE(p[a], nd.hi[a]);
        c[a] += t.m(k) * p[a];
      }
      m += t.m(k), hmax = std::max(hmax, t.h(k));
      if (nd.leaf) ++seen[t.original(k)];
    }
    // Bottom-up sums vs direct sums over the node's particles: rounding only.
    EXPECT_NEAR(nd.mass, m, 1e-13 * m);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(nd.com[a], c[a] / m, 1e-12);
    EXPECT_EQ(nd.hmax, hmax);
    if (nd.leaf) {
      EXPECT_LE(nd.end - nd.begin, 6u);
    }
  }
  for (const int s : seen) EXPECT_EQ(s, 1);  // every particle in exactly one leaf
  // Root quadrupole against its definition.
  const Node& root = nodes[0];
  double q[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double d[3] = {g.x[i] - root.com[0], g.y[i] - root.com[1], g.z[i] - root.com[2]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    q[0] += g.m[i] * (3 * d[0] * d[0] - d2), q[1] += g.m[i] * 3 * d[0] * d[1];
    q[2] += g.m[i] * 3 * d[0] * d[2], q[3] += g.m[i] * (3 * d[1] * d[1] - d2);
    q[4] += g.m[i] * 3 * d[1] * d[2], q[5] += g.m[i] * (3 * d[2] * d[2] - d2);
  }
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(root.quad[k], q[k], 1e-10) << k;
}

TEST(TreeStructure, TargetSubsetAsWithHaloParticles) {
  // Sources = all particles (locals + "halo"), targets = the first 40 %: the tree groups the
  // targets with a tree of their own; same accuracy requirement as the full tree test.
  const test::Gas g = test::plummer(5000, 1.0, 1.0, 13);
  GasView src = g.view(), tgt = src;
  tgt.n = 2000;
  std::vector<double> ax, ay, az, bx, by, bz;
  direct_accelerations(src, tgt, TreeOptions{}, GasOutput::of(tgt.n, ax, ay, az));
  Tree(src, TreeOptions{}).accelerations(tgt, GasOutput::of(tgt.n, bx, by, bz));
  EXPECT_LT(test::quantile(test::relative_errors(bx, by, bz, ax, ay, az), 0.5), 1e-3);
}

TEST(TreeStructure, CoincidentParticlesDoNotBreakTheBuild) {
  // 100 particles at one point (deeper than the 21 Morton levels) plus a distant one.
  test::Gas g;
  for (int i = 0; i < 100; ++i) g.push(0.5, 0.5, 0.5, 0.01, 0.1);
  g.push(3.0, 0.0, 0.0, 1.0, 0.1);
  std::vector<double> ax, ay, az, phi;
  tree_accelerations(g.view(), TreeOptions{}, ax, ay, az, &phi);
  const double r = std::sqrt(2.5 * 2.5 + 0.5);
  EXPECT_NEAR(std::hypot(ax[0], ay[0], az[0]), 1.0 / (r * r), 1e-12);
  EXPECT_NEAR(ax[100], -1.0 * 2.5 / (r * r * r), 1e-12);
}

TEST(Validation, BadInputsThrowTypedErrors) {
  TreeOptions o;
  o.theta = 1.5;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.leaf_size = 0;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.G = -1;
  EXPECT_THROW(o.validate(), InputError);
  const std::vector<double> a(3, 0.0), b(2, 0.0);
  EXPECT_THROW(GasView::of(a, a, a, a, b), InputError);
  test::Gas g = test::plummer(10, 1.0, 1.0, 1);
  g.x[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Tree(g.view(), TreeOptions{}), RunError);
  GasView missing = g.view();
  missing.h = nullptr;
  EXPECT_THROW(Tree(missing, TreeOptions{}), InputError);
}

}  // namespace
}  // namespace orbita::gravity
