// The initial conditions' random numbers do not depend on the standard library's distributions.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/galaxy/random.hpp"

namespace orbita::galaxy {
namespace {

TEST(Random, UniformIsTheTop53BitsOfMt19937_64) {
  // The standard specifies mt19937_64's output sequence exactly (unlike the distributions), so
  // uniform() = (x >> 11) 2^-53 of its outputs gives the same numbers with every library.
  Random r(5489);
  std::mt19937_64 e(5489);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(r.uniform(), static_cast<double>(e() >> 11) * 0x1.0p-53);
}

TEST(Random, NormalAndDirectionMoments) {
  // 1e5 draws: mean 0 and variance 1 of the normal within 5 sigma (0.016, 0.022); unit vectors
  // with mean ~0 (5 sigma = 0.009 per axis).
  Random r(3);
  constexpr int n = 100000;
  double s = 0, s2 = 0;
  Vec3 d = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s += x, s2 += x * x;
    const Vec3 u = r.direction();
    ASSERT_NEAR(u.norm(), 1.0, 1e-12);
    d += u;
  }
  EXPECT_NEAR(s / n, 0.0, 0.016);
  EXPECT_NEAR(s2 / n, 1.0, 0.022);
  EXPECT_LT((d / n).cwiseAbs().maxCoeff(), 0.009);
}

}  // namespace
}  // namespace orbita::galaxy
