// Integrator::state_finite, the run's per-step health check: for every integrator it is true
// along a healthy run and false as soon as any coordinate or velocity of the internal state
// is NaN or infinite (poisoned through a checkpoint, so each integrator's own arrays are hit),
// and it agrees with a value-by-value look at the synchronised state of the healthy run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "orbita/nbody/integrator.hpp"
#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

struct Case {
  const char* label;
  IntegratorKind kind;
  Coordinates coords;
  Splitting split;
  int corrector;
};

bool synchronised_all_finite(const Integrator& in) {
  const PointMasses b = in.synchronised();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!std::isfinite(b.mass[k])) return false;
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(b.pos[k][c]) || !std::isfinite(b.vel[k][c])) return false;
  }
  return true;
}

TEST(StateFinite, TrueAlongARunFalseForAnyBadValue) {
  const Case cases[] = {
      {"wh jacobi dkd, corrector 11", IntegratorKind::wh, Coordinates::jacobi, Splitting::dkd, 11},
      {"wh jacobi kdk", IntegratorKind::wh, Coordinates::jacobi, Splitting::kdk, 0},
      {"wh democratic", IntegratorKind::wh, Coordinates::democratic_heliocentric, Splitting::dkd,
       0},
      {"leapfrog", IntegratorKind::leapfrog, Coordinates::jacobi, Splitting::dkd, 0},
      {"ias15", IntegratorKind::ias15, Coordinates::jacobi, Splitting::dkd, 0},
      {"hybrid", IntegratorKind::hybrid, Coordinates::democratic_heliocentric, Splitting::dkd, 0},
  };
  Options base;
  const PointMasses bodies = test::scene_bodies("outer_solar_system.toml", &base);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    Options o = base;
    o.integrator = c.kind;
    o.coordinates = c.coords;
    o.splitting = c.split;
    o.corrector = c.corrector;
    o.kernel = Kernel::standard;
    auto in = make_integrator(o);
    in->init(bodies, 0.0);
    for (int s = 0; s < 20; ++s) {
      in->step();
      ASSERT_TRUE(in->state_finite()) << "step " << s;
    }
    EXPECT_TRUE(synchronised_all_finite(*in));
    const auto saved = in->save();
    // (A bad mass is refused by restore itself: it names the body order inconsistent.)
    for (const char* key : {"x", "v"}) {
      for (const double bad :
           {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        for (const std::size_t at : {std::size_t{0}, saved.at(key).size() - 1}) {
          SCOPED_TRACE(std::string(key) + "[" + std::to_string(at) + "] = " + std::to_string(bad));
          auto poisoned = saved;
          poisoned.at(key)[at] = bad;
          auto other = make_integrator(o);
          other->init(bodies, 0.0);
          other->restore(poisoned, bodies);
          EXPECT_FALSE(other->state_finite());
        }
      }
    }
    in->restore(saved, bodies);
    EXPECT_TRUE(in->state_finite());
  }
}

}  // namespace
}  // namespace orbita::nbody
