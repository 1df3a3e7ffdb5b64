// Locally essential sets (src/gravity/essential.cpp), without MPI: a 10^4-particle Plummer sphere
// cut into two halves (x < 0 for "rank" A, x >= 0 for B, and a second cut into 3 slabs). Each
// part builds a tree over its own particles plus what the others' trees export to its boxes;
// its forces are held against direct summation over all particles, and must be as accurate as
// one tree over all particles: median and 99th-percentile relative errors within 1.35x of the
// one tree's (measured: 1.04-1.28x). At this size the parts still import 73-96 % as many
// sources as the others hold (a node passes as 5 points); at 1e6 particles in two halves,
// 15-28 % (bench_gravity --essential).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "orbita/gravity/essential.hpp"
#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

struct Split {
  std::vector<test::Gas> parts;
  std::vector<std::vector<std::size_t>> index;  // of each part's particles in the whole
};

Split split(const test::Gas& g, const std::vector<double>& cuts) {
  Split s;
  s.parts.resize(cuts.size() + 1);
  s.index.resize(cuts.size() + 1);
  for (std::size_t i = 0; i < g.size(); ++i) {
    std::size_t p = 0;
    while (p < cuts.size() && g.x[i] >= cuts[p]) ++p;
    s.parts[p].push(g.x[i], g.y[i], g.z[i], g.m[i], g.h[i]);
    s.index[p].push_back(i);
  }
  return s;
}

struct Result {
  double median, p99;
  double imported;  // imported sources per particle of the other parts
};

Result essential_errors(const test::Gas& g, const std::vector<double>& cuts, double theta,
                        const std::vector<double>& rax, const std::vector<double>& ray,
                        const std::vector<double>& raz) {
  TreeOptions o;
  o.theta = theta;
  const Split s = split(g, cuts);
  std::vector<Tree> trees;
  for (const auto& p : s.parts) trees.emplace_back(p.view(), o);
  std::vector<double> ax(g.size()), ay(g.size()), az(g.size());
  double imported = 0, others = 0;
  for (std::size_t a = 0; a < s.parts.size(); ++a) {
    const auto boxes =
        target_boxes(trees[a], nullptr, std::max<std::size_t>(64, s.parts[a].size() / 256));
    test::Gas all = s.parts[a];
    EssentialSet set;
    for (std::size_t b = 0; b < s.parts.size(); ++b)
      if (b != a) essential_set(trees[b], boxes, theta, softening_support(o), set);
    for (std::size_t k = 0; k < set.size(); ++k)
      all.push(set.x[k], set.y[k], set.z[k], set.m[k], set.h[k]);
    imported += static_cast<double>(set.size());
    others += static_cast<double>(g.size() - s.parts[a].size());
    EXPECT_GT(set.point_masses, 0u);
    std::vector<double> px, py, pz;
    tree_accelerations(all.view(), o, px, py, pz);
    for (std::size_t k = 0; k < s.parts[a].size(); ++k) {
      const std::size_t i = s.index[a][k];
      ax[i] = px[k], ay[i] = py[k], az[i] = pz[k];
    }
  }
  const auto e = test::relative_errors(ax, ay, az, rax, ray, raz);
  return {test::quantile(e, 0.5), test::quantile(e, 0.99), imported / others};
}

TEST(EssentialSets, PartsGetTheForcesOfOneTree) {
  const test::Gas g = test::plummer(10000, 1.0, 1.0, 42);
  std::vector<double> rax, ray, raz;
  direct_accelerations(g.view(), TreeOptions{}, rax, ray, raz);
  for (const double theta : {0.5, 0.8}) {
    TreeOptions o;
    o.theta = theta;
    std::vector<double> ax, ay, az;
    tree_accelerations(g.view(), o, ax, ay, az);
    const auto e = test::relative_errors(ax, ay, az, rax, ray, raz);
    const double median = test::quantile(e, 0.5), p99 = test::quantile(e, 0.99);
    for (const auto& cuts : {std::vector<double>{0.0}, std::vector<double>{-0.4, 0.4}}) {
      const Result r = essential_errors(g, cuts, theta, rax, ray, raz);
      std::printf(
          "theta %.1f, %zu parts: median %.2e (one tree %.2e), 99%% %.2e (%.2e); imported %.3f "
          "of the others' particles\n",
          theta, cuts.size() + 1, r.median, median, r.p99, p99, r.imported);
      EXPECT_LE(r.median, 1.35 * median) << "theta " << theta;
      EXPECT_LE(r.p99, 1.35 * p99) << "theta " << theta;
      EXPECT_LT(r.imported, 1.0) << "theta " << theta;
    }
  }
}

TEST(EssentialSets, NothingForNoBoxesAndEverythingAtThetaZero) {
  const test::Gas g = test::plummer(2000, 1.0, 1.0, 7);
  const Tree t(g.view(), TreeOptions{});
  EssentialSet set;
  essential_set(t, {}, 0.5, 2.0, set);
  EXPECT_EQ(set.size(), 0u);
  const std::vector<TargetBox> far{{{100, 100, 100}, {101, 101, 101}}};
  essential_set(t, far, 0.0, 2.0, set);  // theta 0: every node is opened
  EXPECT_EQ(set.particles, g.size());
  EXPECT_EQ(set.point_masses, 0u);
  set.clear();
  essential_set(t, far, 0.5, 2.0, set);  // far away: the root alone, as five point masses
  ASSERT_EQ(set.point_masses, 1u);
  ASSERT_EQ(set.particles, 0u);
  ASSERT_LE(set.size(), 5u);
  // The points keep the root's mass, centre of mass and traceless quadrupole.
  const Node& root = t.nodes()[0];
  double mass = 0, com[3] = {0, 0, 0}, q[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t k = 0; k < set.size(); ++k) {
    EXPECT_GT(set.m[k], 0.0);
    EXPECT_EQ(set.h[k], 0.0);
    mass += set.m[k];
    com[0] += set.m[k] * set.x[k], com[1] += set.m[k] * set.y[k], com[2] += set.m[k] * set.z[k];
  }
  for (std::size_t k = 0; k < set.size(); ++k) {
    const double d[3] = {set.x[k] - root.com[0], set.y[k] - root.com[1], set.z[k] - root.com[2]};
    const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    int c = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) q[c++] += set.m[k] * (3 * d[a] * d[b] - (a == b ? r2 : 0.0));
  }
  EXPECT_NEAR(mass, root.mass, 1e-12);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(com[a] / mass, root.com[a], 1e-12);
  double scale = 0;
  for (double v : root.quad) scale = std::max(scale, std::abs(v));
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(q[c], root.quad[c], 1e-12 * scale) << "component " << c;
}

}  // namespace
}  // namespace orbita::gravity
