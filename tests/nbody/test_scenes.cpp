// The shipped N-body scenes parse, and the solar system one behaves as its header says.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

TEST(Scenes, AllNbodyScenesParse) {
  for (const char* s :
       {"outer_solar_system.toml", "solar_system.toml", "kozai.toml", "close_encounter.toml"}) {
    Options o;
    const PointMasses b = test::scene_bodies(s, &o);
    EXPECT_GE(b.size(), 3u) << s;
    EXPECT_GT(o.dt, 0.0) << s;
    EXPECT_NO_THROW(make_integrator(o)) << s;
  }
}

TEST(Scenes, SolarSystemEnergyWithCorrector) {
  // Header claim: |dE/E| ~ 1e-12 with corrector 11 at dt = P_Mercury / 20 (measured 8e-13 over
  // 20000 steps, ~240 yr, 1000 Mercury orbits, sampled every 100 steps); bound 1e-11.
  Options o;
  const PointMasses b = test::scene_bodies("solar_system.toml", &o);
  auto in = make_integrator(o);
  const test::EnergyTrace e = test::run_energy(*in, b, 20000, 100);
  std::printf("solar system: max|dE/E| %.2e over %.0f yr\n", e.max_abs(), e.t.back() / (2 * M_PI));
  EXPECT_LE(e.max_abs(), 1e-11);
}

}  // namespace
}  // namespace orbita::nbody
