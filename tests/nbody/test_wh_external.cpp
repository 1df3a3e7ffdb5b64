// Wisdom-Holman with an external force (the disc coupling's hook) in both coordinate systems.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/nbody/integrator.hpp"
#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

// A uniform field g on every body accelerates the centre of mass by g and leaves the motion
// relative to the star alone, in Jacobi and in democratic heliocentric coordinates alike. Positions
// relative to the star must match a field-free run to round-off: 1e-11 relative after 2000 steps
// of the outer solar system (Jacobi measures 3.8e-12: g passes through the Jacobi transforms and
// cancels to round-off each step; a wrong split of the kick between V_0 and V_i gives ~1e-2).
void check_uniform_field(Coordinates c) {
  Options o;
  PointMasses b = test::scene_bodies("outer_solar_system.toml", &o);
  o.coordinates = c;
  o.corrector = 0;
  const Vec3 g(1e-6, -2e-6, 0.5e-6);
  auto with = make_integrator(o), without = make_integrator(o);
  with->set_external_force([&](const PointMasses& p, std::vector<Vec3>& acc) {
    for (std::size_t i = 0; i < p.size(); ++i) acc[i] = g;
  });
  with->init(b, 0.0);
  without->init(b, 0.0);
  for (int i = 0; i < 2000; ++i) {
    with->step();
    without->step();
  }
  const PointMasses p = with->synchronised(), q = without->synchronised();
  double rel = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const Vec3 dp = p.pos[k] - p.pos[0], dq = q.pos[k] - q.pos[0];
    rel = std::max(rel, (dp - dq).norm() / dq.norm());
  }
  EXPECT_LE(rel, 1e-11);
  // The centre of mass falls freely: x_cm(t) - x_cm(0) - v_cm t = g t^2 / 2 (1e-10 of it).
  Vec3 dcom = Vec3::Zero();
  double M = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    dcom += p.mass[k] * (p.pos[k] - q.pos[k]);
    M += p.mass[k];
  }
  dcom /= M;
  const double t = with->time();
  EXPECT_LT((dcom - 0.5 * t * t * g).norm(), 1e-10 * (0.5 * t * t * g.norm()));
}

TEST(WhExternal, UniformFieldJacobi) {
  check_uniform_field(Coordinates::jacobi);
}
TEST(WhExternal, UniformFieldDemocraticHeliocentric) {
  check_uniform_field(Coordinates::democratic_heliocentric);
}

}  // namespace
}  // namespace orbita::nbody
