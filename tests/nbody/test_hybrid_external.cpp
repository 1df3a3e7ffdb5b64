// Hybrid integrator with an external force (the disc coupling's hook), during an encounter.
#include <gtest/gtest.h>

#include <cmath>

#include "hybrid/hybrid.hpp"
#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

TEST(HybridExternal, UniformFieldMovesOnlyTheCentreOfMass) {
  // A uniform field g on every body accelerates the centre of mass by g and leaves the relative
  // motion alone. In the democratic split the kick gives V_0 += h g and V_i += h (g - g) = 0, so
  // positions relative to the star must match a field-free run to round-off (1e-13 relative after
  // 2000 steps through encounters of the scattering scene), and the centre of mass must be at
  // g t^2 / 2 (to 1e-12 of it: the summation of 2000 increments).
  Options o;
  PointMasses b = test::scene_bodies("close_encounter.toml", &o);
  for (auto& r : b.radius) r = 0.0;
  const Vec3 g(1e-6, -2e-6, 0.5e-6);
  auto with = make_integrator(o), without = make_integrator(o);
  with->set_external_force([&](const PointMasses& p, std::vector<Vec3>& acc) {
    for (std::size_t i = 0; i < p.size(); ++i) acc[i] = g;
  });
  with->init(b, 0.0);
  without->init(b, 0.0);
  int flagged = 0;
  for (int i = 0; i < 2000; ++i) {
    with->step();
    without->step();
    flagged += dynamic_cast<detail::Hybrid&>(*with).last_flags().any();
  }
  const PointMasses p = with->synchronised(), q = without->synchronised();
  double rel = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const Vec3 dp = p.pos[k] - p.pos[0], dq = q.pos[k] - q.pos[0];
    rel = std::max(rel, (dp - dq).norm() / dq.norm());
  }
  Vec3 com = Vec3::Zero();
  double M = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    com += p.mass[k] * p.pos[k];
    M += p.mass[k];
  }
  com /= M;
  const double t = with->time();
  std::printf("uniform field: %d flagged steps, relative-orbit change %.2e\n", flagged, rel);
  EXPECT_GT(flagged, 0);
  EXPECT_LE(rel, 1e-13);
  EXPECT_LT((com - 0.5 * t * t * g).norm(), 1e-12 * (0.5 * t * t * g.norm()));
}

}  // namespace
}  // namespace orbita::nbody
