// The fused drift-kick-drift step of a Jacobi system with many test particles (one parallel
// region per step, wh/test_particle_step.cpp) against the same step made of the named operators
// (drift, interaction, kick): the same bytes, not merely close.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "common/flat_system.hpp"
#include "orbita/nbody/elements.hpp"
#include "test_particle_ring.hpp"
#include "wh/wisdom_holman.hpp"

namespace orbita::nbody {
namespace {

PointMasses planets_and_test_particles(int n_test) {
  PointMasses b;
  b.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  for (int p = 0; p < 3; ++p) {
    Elements el;
    el.a = 1.0 + 0.8 * p;
    el.e = 0.04 * (p + 1);
    el.inc = 0.02 * p;
    el.f = 1.3 * p;
    const StateVector s = elements_to_cartesian(1.0 + 1e-3, el);
    b.add("planet" + std::to_string(p), 1e-3, 0.0, s.r, s.v);
  }
  add_test_particles(b, {n_test, 3.5, 0.0005, 0.2, 9, 0.01, 13, 0.43});
  return b;
}

TEST(WisdomHolmanFusedStep, SameBytesAsTheNamedOperators) {
  const PointMasses b = planets_and_test_particles(3000);  // above the threaded threshold
  Options o;
  o.dt = 0.07;
  detail::WisdomHolman fused(o), parts(o);
  fused.init(b, 0.0);
  parts.init(b, 0.0);
  ASSERT_TRUE(fused.fused_test_particle_step());
  constexpr int kSteps = 6;
  for (int i = 0; i < kSteps; ++i) fused.step();

  // The same steps by hand on the canonical state: the first drift is a half one.
  auto s = parts.save();
  std::vector<Vec3> x, v;
  detail::unflatten(s.at("x"), x);
  detail::unflatten(s.at("v"), v);
  for (int i = 0; i < kSteps; ++i) {
    parts.drift(i == 0 ? 0.5 * o.dt : o.dt, x.data(), v.data());
    parts.kernel_interaction(x.data(), v.data());
    parts.apply_kick(o.dt, v.data());
  }
  const auto f = fused.save();
  const std::vector<double> px = detail::flatten(x), pv = detail::flatten(v);
  ASSERT_EQ(f.at("x").size(), px.size());
  EXPECT_EQ(std::memcmp(f.at("x").data(), px.data(), px.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(f.at("v").data(), pv.data(), pv.size() * sizeof(double)), 0);
  // And it moved: the comparison is not between two untouched states.
  EXPECT_NE(f.at("x"), s.at("x"));
}

TEST(WisdomHolmanFusedStep, AppliesOnlyWhereItIsTheSameStep) {
  Options o;
  o.dt = 0.07;
  detail::WisdomHolman few(o), kdk([&] {
    Options k = o;
    k.splitting = Splitting::kdk;
    return k;
  }());
  few.init(planets_and_test_particles(100), 0.0);
  kdk.init(planets_and_test_particles(3000), 0.0);
  EXPECT_FALSE(few.fused_test_particle_step());  // below the threaded threshold
  EXPECT_FALSE(kdk.fused_test_particle_step());
}

}  // namespace
}  // namespace orbita::nbody
