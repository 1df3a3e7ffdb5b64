// Neighbour search against brute force, open and periodic, with strongly varying h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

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

void check(const Box& box) {
  const Cloud c = make_cloud(3000, 11, box);
  NeighbourTree t;
  t.build(c.x.data(), c.y.data(), c.z.data(), c.x.size(), box);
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

TEST(NeighbourTree, MatchesBruteForceOpen) {
  check(Box{{0, 0, 0}, {1, 1, 1}, {false, false, false}});
}

TEST(NeighbourTree, MatchesBruteForcePeriodic) {
  check(Box{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {true, true, true}});
}

TEST(NeighbourTree, MatchesBruteForceMixedPeriodicity) {
  check(Box{{0, 0, 0}, {1, 2, 1}, {true, false, true}});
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
      if (std::sqrt(dx * dx + dy * dy + dz * dz) < 2.0 * c.h[j]) want.insert(static_cast<std::uint32_t>(j));
    }
    ASSERT_EQ(found, want);
  }
}

}  // namespace
}  // namespace orbita::sph
