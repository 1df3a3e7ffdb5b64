// Neighbour search against brute force, open and periodic, with strongly varying h.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "orbita/core/errors.hpp"
#include "orbita/sph/tree.hpp"

namespace orbita::sph {
namespace {

struct Cloud {
  std::vector<double> x, y, z, h;
};

Cloud make_cloud(std::size_t n, unsigned seed, const Box& box) {
  Cloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    // Clustered: half the points in a small clump, so h varies by ~10x.
    const bool clump = i % 2 == 0;
    double p[3];
    for (int a = 0; a < 3; ++a)
      p[a] = clump ? box.lo[a] + 0.1 * box.length(a) * u(rng) : box.lo[a] + box.length(a) * u(rng);
    c.x.push_back(p[0]);
    c.y.push_back(p[1]);
    c.z.push_back(p[2]);
    c.h.push_back(clump ? 0.01 + 0.01 * u(rng) : 0.05 + 0.05 * u(rng));
  }
  return c;
}

// Brute-force neighbours of i: |r_ij| < R h_i (gather) or < R max(h_i, h_j) (symmetric).
std::set<std::uint32_t> brute(const Cloud& c, const Box& box, std::size_t i, double R, bool sym) {
  std::set<std::uint32_t> s;
  for (std::size_t j = 0; j < c.x.size(); ++j) {
    const double dx = box.separation(0, c.x[i] - c.x[j]);
    const double dy = box.separation(1, c.y[i] - c.y[j]);
    const double dz = box.separation(2, c.z[i] - c.z[j]);
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double reach = sym ? R * std::max(c.h[i], c.h[j]) : R * c.h[i];
    if (r < reach) s.insert(static_cast<std::uint32_t>(j));
  }
  return s;
}

// Moves every point by up to `step` per axis, wrapped into the box on periodic axes.
void drift(Cloud& c, const Box& box, double step, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-step, step);
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    c.x[i] = box.wrap(0, c.x[i] + u(rng));
    c.y[i] = box.wrap(1, c.y[i] + u(rng));
    c.z[i] = box.wrap(2, c.z[i] + u(rng));
  }
}

// Gathered candidates, filtered by the criterion, equal the brute-force neighbours. refit_step
// > 0: the tree is built, then the points drift by up to refit_step and the tree is refitted.
// n_first > 0: the root splits the points at n_first (a rank's own particles and its ghosts).
void check(const Box& box, double refit_step = 0, std::size_t n_first = 0) {
  Cloud c = make_cloud(3000, 11, box);
  NeighbourTree t;
  t.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box, 16, n_first);
  if (refit_step > 0) {
    drift(c, box, refit_step, 4);
    t.refit(c.x.data(), c.y.data(), c.z.data(), c.x.size());
  }
  t.update_hmax(c.h.data());
  const double R = 2.0;
  Candidates cand;
  std::size_t tested = 0;
  for (std::size_t l = 0; l < t.leaves().size(); l += 7) {
    const auto& node = t.node(t.leaves()[l]);
    for (bool sym : {false, true}) {
      t.gather(l, R * node.hmax, sym ? R : 0.0, cand);
      for (std::uint32_t k = node.start; k < node.start + node.count; ++k) {
        const std::uint32_t i = t.order()[k];
        std::set<std::uint32_t> found;
        for (std::size_t q = 0; q < cand.size(); ++q) {
          const std::uint32_t j = cand.j[q];
          // Candidate positions carry the periodic image: use them unwrapped.
          const double dx = c.x[i] - cand.x[q], dy = c.y[i] - cand.y[q], dz = c.z[i] - cand.z[q];
          const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double reach = sym ? R * std::max(c.h[i], c.h[j]) : R * c.h[i];
          if (r < reach) found.insert(j);
        }
        ASSERT_EQ(found, brute(c, box, i, R, sym)) << "particle " << i << " symmetric " << sym;
        ++tested;
      }
    }
  }
  EXPECT_GT(tested, 500u);
}

// n(c) = 1 for c <= L, else internal + n(c/2) + n(c - c/2), by direct recursion.
std::size_t direct_subtree(std::uint32_t c, std::uint32_t L, int internal) {
  if (c <= L) return 1;
  return internal + direct_subtree(c / 2, L, internal) + direct_subtree(c - c / 2, L, internal);
}

TEST(NeighbourTree, SubtreeSizeMatchesDirectRecursion) {
  for (std::uint32_t L : {1u, 2u, 3u, 16u})
    for (std::uint32_t c = 1; c < 3000; ++c)
      for (int internal : {0, 1})
        ASSERT_EQ(NeighbourTree::subtree_size(c, L, internal), direct_subtree(c, L, internal))
            << "count " << c << " leaf size " << L << " internal " << internal;
}

// Walks the pre-order node array from the root and checks the layout the walk and the solver
// rely on: left child = parent + 1, children split the parent's slot range at the median of
// the widest axis, leaves (at most leaf_size points) listed left to right in leaves(), every
// node reached once, node boxes tight around their points; order() a permutation.
void check_structure(const NeighbourTree& t, const Cloud& c, std::uint32_t leaf_size) {
  std::vector<std::uint32_t> perm = t.order();
  std::sort(perm.begin(), perm.end());
  std::vector<std::uint32_t> want(c.x.size());
  std::iota(want.begin(), want.end(), 0u);
  ASSERT_EQ(perm, want);
  const double* pos[3] = {c.x.data(), c.y.data(), c.z.data()};
  std::vector<std::uint32_t> stack{0}, leaves;
  std::size_t visited = 0;
  while (!stack.empty()) {
    const std::uint32_t ni = stack.back();
    stack.pop_back();
    ASSERT_LT(ni, t.node_count());
    ++visited;
    const auto& nd = t.node(ni);
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::uint32_t k = nd.start; k < nd.start + nd.count; ++k)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], pos[a][t.order()[k]]);
        hi[a] = std::max(hi[a], pos[a][t.order()[k]]);
      }
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(nd.lo[a], lo[a]);
      ASSERT_EQ(nd.hi[a], hi[a]);
    }
    if (nd.right < 0) {
      ASSERT_LE(nd.count, leaf_size);
      leaves.push_back(ni);
      continue;
    }
    const auto& left = t.node(ni + 1);
    const auto& right = t.node(static_cast<std::size_t>(nd.right));
    ASSERT_EQ(left.start, nd.start);
    ASSERT_EQ(left.count, nd.count / 2);
    ASSERT_EQ(right.start, nd.start + left.count);
    ASSERT_EQ(right.count, nd.count - left.count);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
    ASSERT_LE(left.hi[axis], right.lo[axis]) << "node " << ni;
    stack.push_back(static_cast<std::uint32_t>(nd.right));
    stack.push_back(ni + 1);
  }
  EXPECT_EQ(visited, t.node_count());
  ASSERT_EQ(leaves, t.leaves());
}

TEST(NeighbourTree, LayoutIsConsistentAndIndependentOfThreads) {
  // 200k points: above the size (32k) at which subtrees are built as parallel tasks.
  const Box box{{0, 0, 0}, {1, 1, 1}, {true, true, true}};
  const Cloud c = make_cloud(200000, 3, box);
  const int saved = omp_get_max_threads();
  NeighbourTree serial, parallel;
  omp_set_num_threads(1);
  serial.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box, 16);
  omp_set_num_threads(2);
  parallel.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box, 16);
  omp_set_num_threads(saved);
  check_structure(parallel, c, 16);
  ASSERT_EQ(serial.order(), parallel.order());
  ASSERT_EQ(serial.leaves(), parallel.leaves());
  ASSERT_EQ(serial.node_count(), parallel.node_count());
  for (std::size_t i = 0; i < serial.node_count(); ++i)
    ASSERT_EQ(serial.node(i).right, parallel.node(i).right);
  // Odd leaf size and a count that is not a power of two (uneven splits).
  NeighbourTree odd;
  const Cloud c2 = make_cloud(1237, 8, box);
  odd.build(c2.x.data(), c2.y.data(), c2.z.data(), c2.x.size(), box, 5);
  check_structure(odd, c2, 5);
}

TEST(NeighbourTree, MatchesBruteForceOpen) {
  check(Box{{0, 0, 0}, {1, 1, 1}, {false, false, false}});
}

TEST(NeighbourTree, MatchesBruteForcePeriodic) {
  check(Box{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {true, true, true}});
}

TEST(NeighbourTree, TwoPartRootMatchesBruteForce) {
  check(Box{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {true, true, true}}, 0, 2011);
  check(Box{{0, 0, 0}, {1, 1, 1}, {false, false, false}}, 0, 17);
}

// build(..., n_first): the root's children are the subtrees over points [0, n_first) and
// [n_first, n), each laid out as a tree of its own; no leaf mixes the two; the same layout on
// 1 and 2 threads.
TEST(NeighbourTree, TwoPartRootKeepsThePartsApart) {
  const Box box{{0, 0, 0}, {1, 1, 1}, {true, true, true}};
  const Cloud c = make_cloud(200000, 5, box);
  const std::size_t first = 150001;
  const int saved = omp_get_max_threads();
  NeighbourTree serial, parallel;
  omp_set_num_threads(1);
  serial.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box, 16, first);
  omp_set_num_threads(2);
  parallel.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box, 16, first);
  omp_set_num_threads(saved);
  ASSERT_EQ(serial.order(), parallel.order());
  ASSERT_EQ(serial.leaves(), parallel.leaves());
  const auto& root = parallel.node(0);
  ASSERT_EQ(parallel.node(1).count, first);
  ASSERT_EQ(parallel.node(static_cast<std::size_t>(root.right)).count, c.x.size() - first);
  ASSERT_EQ(parallel.node_count(), 1 + NeighbourTree::subtree_size(first, 16, 1) +
                                       NeighbourTree::subtree_size(200000 - first, 16, 1));
  for (std::size_t k = 0; k < c.x.size(); ++k)
    ASSERT_EQ(parallel.order()[k] < first, k < first) << "slot " << k;
  for (std::uint32_t l : parallel.leaves()) {
    const auto& nd = parallel.node(l);
    ASSERT_LE(nd.count, 16u);
    ASSERT_EQ(nd.start < first, nd.start + nd.count - 1 < first) << "leaf at slot " << nd.start;
  }
}

TEST(NeighbourTree, MatchesBruteForceMixedPeriodicity) {
  check(Box{{0, 0, 0}, {1, 2, 1}, {true, false, true}});
}

// A refitted tree answers exactly for moved points: 0.02 is ~2 leaf widths of the 3000-point
// cloud, and some points cross the periodic boundaries (their leaves then span the box).
TEST(NeighbourTree, RefitAfterDriftMatchesBruteForceOpen) {
  check(Box{{0, 0, 0}, {1, 1, 1}, {false, false, false}}, 0.02);
}

TEST(NeighbourTree, RefitAfterDriftMatchesBruteForcePeriodic) {
  check(Box{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {true, true, true}}, 0.02);
}

TEST(NeighbourTree, RefitKeepsOrderAndGivesTightLeafBoxes) {
  const Box box{{0, 0, 0}, {1, 1, 1}, {true, true, true}};
  Cloud c = make_cloud(50000, 9, box);
  NeighbourTree t;
  t.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box);
  const std::vector<std::uint32_t> order = t.order();
  drift(c, box, 0.01, 6);
  t.refit(c.x.data(), c.y.data(), c.z.data(), c.x.size());
  ASSERT_EQ(t.order(), order);
  const double* pos[3] = {c.x.data(), c.y.data(), c.z.data()};
  for (std::size_t i = 0; i < t.node_count(); ++i) {
    const auto& nd = t.node(i);
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::uint32_t k = nd.start; k < nd.start + nd.count; ++k)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], pos[a][order[k]]);
        hi[a] = std::max(hi[a], pos[a][order[k]]);
      }
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(nd.lo[a], lo[a]) << "node " << i;
      ASSERT_EQ(nd.hi[a], hi[a]) << "node " << i;
    }
  }
  EXPECT_THROW(t.refit(c.x.data(), c.y.data(), c.z.data(), c.x.size() - 1), RunError);
}

// adopt() over arrays already in tree order is the build: the same layout, identity order and
// the same boxes to the bit (for any count, leaf size and box), so a substep's tree does not
// depend on earlier builds; over arrays in any other order it still answers exactly.
TEST(NeighbourTree, AdoptOverTreeOrderedArraysIsTheBuild) {
  const Box periodic{{0, 0, 0}, {1, 1, 1}, {true, true, true}};
  const Box open{{0, 0, 0}, {1, 1, 1}, {false, false, false}};
  for (const Box& box : {periodic, open})
    for (const std::size_t n :
         {std::size_t{1}, std::size_t{17}, std::size_t{1000}, std::size_t{50001}})
      for (const int leaf : {1, 16}) {
        SCOPED_TRACE("n " + std::to_string(n) + ", leaf " + std::to_string(leaf));
        const Cloud c = make_cloud(n, 21, box);
        NeighbourTree built;
        built.build(c.x.data(), c.y.data(), c.z.data(), n, box, leaf);
        Cloud sorted;
        for (const std::uint32_t i : built.order()) {
          sorted.x.push_back(c.x[i]);
          sorted.y.push_back(c.y[i]);
          sorted.z.push_back(c.z[i]);
        }
        NeighbourTree adopted;
        adopted.adopt(sorted.x.data(), sorted.y.data(), sorted.z.data(), n, box, leaf);
        ASSERT_EQ(adopted.node_count(), built.node_count());
        ASSERT_EQ(adopted.leaves(), built.leaves());
        for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(adopted.order()[k], k);
        for (std::size_t i = 0; i < built.node_count(); ++i) {
          const auto &a = adopted.node(i), &b = built.node(i);
          ASSERT_EQ(a.start, b.start) << "node " << i;
          ASSERT_EQ(a.count, b.count) << "node " << i;
          ASSERT_EQ(a.right, b.right) << "node " << i;
          for (int d = 0; d < 3; ++d) {
            ASSERT_EQ(a.lo[d], b.lo[d]) << "node " << i;
            ASSERT_EQ(a.hi[d], b.hi[d]) << "node " << i;
            ASSERT_EQ(a.centre[d], b.centre[d]) << "node " << i;
            ASSERT_EQ(a.half[d], b.half[d]) << "node " << i;
          }
        }
      }
  // Unsorted input: loose boxes, exact answers.
  Cloud c = make_cloud(3000, 22, periodic);
  NeighbourTree t;
  t.adopt(c.x.data(), c.y.data(), c.z.data(), c.x.size(), periodic);
  t.update_hmax(c.h.data());
  Candidates cand;
  for (std::size_t l = 0; l < t.leaves().size(); l += 7) {
    const auto& leaf = t.node(t.leaves()[l]);
    t.gather(l, 2.0 * leaf.hmax, 0.0, cand);
    std::set<std::uint32_t> found(cand.j.begin(), cand.j.end());
    for (std::uint32_t k = leaf.start; k < leaf.start + leaf.count; ++k)
      for (const std::uint32_t j : brute(c, periodic, k, 2.0, false))
        ASSERT_TRUE(found.count(j)) << "leaf " << l << " particle " << k << " misses " << j;
  }
}

TEST(NeighbourTree, PointQueryFindsEveryKernelReachingThePoint) {
  const Box box{{0, 0, 0}, {1, 1, 1}, {true, true, true}};
  const Cloud c = make_cloud(2000, 5, box);
  NeighbourTree t;
  t.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box);
  t.update_hmax(c.h.data());
  Candidates cand;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const double p[3] = {u(rng), u(rng), u(rng)};
    t.gather_point(p[0], p[1], p[2], 0.0, 2.0, cand);
    std::set<std::uint32_t> found, want;
    for (std::size_t q = 0; q < cand.size(); ++q) {
      const double dx = p[0] - cand.x[q], dy = p[1] - cand.y[q], dz = p[2] - cand.z[q];
      if (std::sqrt(dx * dx + dy * dy + dz * dz) < 2.0 * c.h[cand.j[q]]) found.insert(cand.j[q]);
    }
    for (std::size_t j = 0; j < c.x.size(); ++j) {
      const double dx = box.separation(0, p[0] - c.x[j]), dy = box.separation(1, p[1] - c.y[j]),
                   dz = box.separation(2, p[2] - c.z[j]);
      if (std::sqrt(dx * dx + dy * dy + dz * dz) < 2.0 * c.h[j])
        want.insert(static_cast<std::uint32_t>(j));
    }
    ASSERT_EQ(found, want);
  }
}

}  // namespace
}  // namespace orbita::sph
