// Rotation curves from the particles (rotation_curve.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "orbita/core/errors.hpp"
#include "orbita/maps/group_view.hpp"
#include "orbita/maps/rotation_curve.hpp"
#include "orbita/test_support/galaxy_samples.hpp"

namespace orbita::maps {
namespace {

// A snapshot read back in memory: the io::ParticleGroup of a collisionless set.
io::ParticleGroup group_of(const CollisionlessParticles& p, CollisionlessType t) {
  const ParticleGroupView v = p.view(t);
  io::ParticleGroup g;
  g.count = v.count;
  g.ids.assign(v.ids, v.ids + v.count);
  for (const FieldView& f : v.fields) {
    io::Dataset d;
    d.info = f.info;
    d.components = f.components;
    for (std::size_t i = 0; i < v.count; ++i)
      for (int c = 0; c < f.components; ++c) d.values.push_back(f.at(i, c));
    g.fields.push_back(std::move(d));
  }
  return g;
}

// 1e5 particles of a Hernquist sphere (M = 1, a = 1), centred on its potential minimum: v_c(r)
// against sqrt(M r) / (r + a) within 3 % from 0.2 a (800 particles inside) to 10 a.
TEST(RotationCurve, HernquistSphereMatchesTheAnalyticCurve) {
  io::Snapshot s;
  const CollisionlessParticles halo = test_support::hernquist_sphere(100000, 1.0, 1.0, 5);
  s.dark_matter = group_of(halo, CollisionlessType::dark_matter);
  RotationCurveOptions o;
  o.r_max = 10;
  o.points = 50;
  const RotationCurve rc = rotation_curve(s, o);
  EXPECT_EQ(rc.centre.method, "potential minimum of the dark matter");
  ASSERT_EQ(rc.measured.size(), 1u);
  EXPECT_EQ(rc.measured[0].name, "dark matter");
  int checked = 0;
  double worst = 0;
  for (std::size_t k = 0; k < rc.R.size(); ++k) {
    const double r = rc.R[k];
    if (r < 0.2) continue;
    const double ratio = rc.measured[0].v[k] / (std::sqrt(r) / (r + 1));
    EXPECT_NEAR(ratio, 1.0, 0.03) << "r = " << r;
    worst = std::max(worst, std::abs(ratio - 1));
    ++checked;
  }
  std::printf("Hernquist v_c: largest relative deviation %.4f over %d radii\n", worst, checked);
  EXPECT_GT(checked, 40);
}

// Several components get a total (their masses summed, v_c^2 adding); the provider's curves of
// the right length are kept, others dropped; without Potentials the centre is the shrinking-sphere
// centre of mass.
TEST(RotationCurve, ComponentsTotalAndAnalyticCurves) {
  io::Snapshot s;
  CollisionlessParticles stars = test_support::exponential_disc(5000, 0.2, 1.0, 0.1, 1);
  s.stars = group_of(stars, CollisionlessType::stars);
  s.dark_matter =
      group_of(test_support::hernquist_sphere(5000, 1.0, 3.0, 2), CollisionlessType::dark_matter);
  RotationCurveOptions o;
  o.r_max = 5, o.points = 20;
  int calls = 0;
  const RotationCurve rc = rotation_curve(
      s, o, [&](const std::string&, const std::vector<double>& R) -> std::vector<AnalyticCurve> {
        ++calls;
        return {{"halo", std::vector<double>(R.size(), 0.5)}, {"bad", {1.0}}};
      });
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(rc.measured.size(), 3u);
  EXPECT_EQ(rc.measured[2].name, "total");
  for (std::size_t k = 0; k < rc.R.size(); ++k) {
    const double a = rc.measured[0].v[k], b = rc.measured[1].v[k];
    EXPECT_NEAR(rc.measured[2].v[k], std::sqrt(a * a + b * b), 1e-12);
  }
  ASSERT_EQ(rc.analytic.size(), 1u);
  EXPECT_EQ(rc.analytic[0].name, "halo");
  EXPECT_EQ(rc.centre.method, "shrinking-sphere centre of mass of the stars");
  EXPECT_THROW(rotation_curve(io::Snapshot{}), InputError);
}

}  // namespace
}  // namespace orbita::maps
