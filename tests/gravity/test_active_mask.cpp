// Target masks (GasOutput::active, for individual time steps): the tree walk, the direct sum
// and the gas side of the gas-point forces evaluate exactly the selected targets, with the same
// result as an unmasked call, and leave the other entries untouched.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

constexpr double kUntouched = 12345.0;  // sentinel in the outputs of inactive targets

// Every 7th particle plus a random ~5 %: some tree groups hold several active targets, many none.
std::vector<std::uint8_t> sparse_mask(std::size_t n) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::uint8_t> a(n, 0);
  for (std::size_t i = 0; i < n; ++i) a[i] = (i % 7 == 0 || u(rng) < 0.05) ? 1 : 0;
  return a;
}

struct Out {
  std::vector<double> ax, ay, az, phi;
  explicit Out(std::size_t n, double v = 0.0) : ax(n, v), ay(n, v), az(n, v), phi(n, v) {}
  GasOutput view(const std::vector<std::uint8_t>* mask = nullptr) {
    return {ax.data(), ay.data(), az.data(), phi.data(), mask ? mask->data() : nullptr};
  }
};

// Masked and unmasked walks visit the same source lists for an active target, so the results
// are identical to the last bit (same operations in the same order): tolerance 0.
void expect_masked_equals_full(const Out& full, const Out& masked,
                               const std::vector<std::uint8_t>& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i]) {
      ASSERT_EQ(masked.ax[i], full.ax[i]) << i;
      ASSERT_EQ(masked.az[i], full.az[i]) << i;
      ASSERT_EQ(masked.phi[i], full.phi[i]) << i;
    } else {
      ASSERT_EQ(masked.ax[i], kUntouched) << i;
      ASSERT_EQ(masked.phi[i], kUntouched) << i;
    }
  }
}

TEST(ActiveMask, TreeWalkEvaluatesOnlyActiveTargets) {
  const test::Gas g = test::plummer(3000, 1.0, 1.0, 3);
  const auto a = sparse_mask(g.size());
  TreeOptions o;
  Out full(g.size()), masked(g.size(), kUntouched);
  const Tree tree(g.view(), o);
  tree.accelerations(g.view(), full.view());
  tree.accelerations(g.view(), masked.view(&a));
  expect_masked_equals_full(full, masked, a);
}

TEST(ActiveMask, DirectSumEvaluatesOnlyActiveTargets) {
  const test::Gas g = test::plummer(800, 1.0, 1.0, 4);
  const auto a = sparse_mask(g.size());
  TreeOptions o;
  Out full(g.size()), masked(g.size(), kUntouched);
  direct_accelerations(g.view(), g.view(), o, full.view());
  direct_accelerations(g.view(), g.view(), o, masked.view(&a));
  expect_masked_equals_full(full, masked, a);
}

// The points always feel all the gas; only the gas side is masked.
TEST(ActiveMask, PointForcesMaskTheGasSideOnly) {
  const test::Gas g = test::plummer(1000, 1.0, 1.0, 6);
  const auto a = sparse_mask(g.size());
  const std::vector<Vec3> pos{Vec3(0.2, 0.0, 0.1), Vec3(-1.0, 0.5, 0.0)};
  const std::vector<double> m{0.3, 0.01}, eps{0.05, 0.1};
  TreeOptions o;
  Out full(g.size()), masked(g.size());  // this function adds to its outputs: both start at 0
  std::vector<Vec3> pf(2, Vec3::Zero()), pm(2, Vec3::Zero());
  const double Ef = point_mass_gas_forces(g.view(), PointView::of(pos, m, &eps), o, full.view(),
                                          {pf.data(), nullptr});
  const double Em = point_mass_gas_forces(g.view(), PointView::of(pos, m, &eps), o, masked.view(&a),
                                          {pm.data(), nullptr});
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_NE(full.ax[i], 0.0) << i;
    ASSERT_EQ(masked.ax[i], a[i] ? full.ax[i] : 0.0) << i;
    ASSERT_EQ(masked.phi[i], a[i] ? full.phi[i] : 0.0) << i;
  }
  // Point accelerations and the energy sum over every gas particle, masked or not: the same
  // terms; only the order in which threads' partial sums are combined may differ (a few ulp),
  // hence 1e-14 relative.
  for (std::size_t k = 0; k < 2; ++k) EXPECT_LE((pm[k] - pf[k]).norm(), 1e-14 * pf[k].norm()) << k;
  EXPECT_NEAR(Em, Ef, 1e-14 * std::abs(Ef));
}

}  // namespace
}  // namespace orbita::gravity
