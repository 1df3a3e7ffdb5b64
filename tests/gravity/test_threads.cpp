// Each target's sum is formed by one thread in a fixed order, so the result must not depend on
// the number of OpenMP threads: bit-identical, not merely close.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

TEST(GravityThreads, TreeAndDirectAreBitIdenticalAcrossThreadCounts) {
  const test::Gas g = test::plummer(4000, 1.0, 1.0, 17);
  const int saved = omp_get_max_threads();
  std::vector<double> a1, b1, c1, p1, a2, b2, c2, p2, d1, d2, e1, e2, f1, f2;
  omp_set_num_threads(1);
  tree_accelerations(g.view(), TreeOptions{}, a1, b1, c1, &p1);
  direct_accelerations(g.view(), TreeOptions{}, d1, e1, f1);
  omp_set_num_threads(2);
  tree_accelerations(g.view(), TreeOptions{}, a2, b2, c2, &p2);
  direct_accelerations(g.view(), TreeOptions{}, d2, e2, f2);
  omp_set_num_threads(saved);
  EXPECT_EQ(a1, a2);
  EXPECT_EQ(b1, b2);
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(p1, p2);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(f1, f2);
}

}  // namespace
}  // namespace orbita::gravity
