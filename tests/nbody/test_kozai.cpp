// Kozai-Lidov cycles: WH against IAS15 and against the quadrupole prediction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "orbita/nbody/elements.hpp"
#include "scene_fixture.hpp"

namespace orbita::nbody {
namespace {

// The secular maxima of the planet's eccentricity about the star: the largest sample of each
// high-e phase (e > 0.4), which hides the short-period ripples of the osculating e.
std::vector<double> eccentricity_maxima(Integrator& in, const PointMasses& b, double t_end,
                                        double sample_dt) {
  in.init(b, 0.0);
  std::vector<double> maxima;
  double current = 0.0;
  for (double t = sample_dt; t <= t_end; t += sample_dt) {
    in.integrate_to(t);
    const PointMasses s = in.synchronised();
    const double e =
        cartesian_to_elements(s.mass[0] + s.mass[1], s.pos[1] - s.pos[0], s.vel[1] - s.vel[0]).e;
    if (e > 0.4) {
      current = std::max(current, e);
    } else if (current > 0.0) {
      maxima.push_back(current);
      current = 0.0;
    }
  }
  return maxima;
}

TEST(Kozai, EccentricityMaximaMatchIas15AndQuadrupoleTheory) {
  Options o;
  const PointMasses b = test::scene_bodies("kozai.toml", &o);
  const double t_end = 25000.0, sample = 2.0;  // ~2 inner orbits: resolves the broad e peak
  auto wh = make_integrator(o);
  const std::vector<double> m_wh = eccentricity_maxima(*wh, b, t_end, sample);
  Options r;
  r.integrator = IntegratorKind::ias15;
  auto ias = make_integrator(r);
  const std::vector<double> m_ref = eccentricity_maxima(*ias, b, t_end, sample);
  ASSERT_GE(m_ref.size(), 2u);
  ASSERT_EQ(m_wh.size(), m_ref.size());
  const double theory =
      std::sqrt(1.0 - 5.0 / 3.0 * std::pow(std::cos(65.0 * std::numbers::pi / 180), 2));
  for (std::size_t k = 0; k < m_ref.size(); ++k) {
    std::printf("Kozai maximum %zu: WH %.5f IAS15 %.5f quadrupole theory %.3f\n", k, m_wh[k],
                m_ref[k], theory);
    EXPECT_LE(std::fabs(m_wh[k] - m_ref[k]) / m_ref[k], 0.01);  // bound 1 %
    // Test-particle quadrupole theory neglects the planet's mass, the octupole of the inner orbit
    // and short-period terms (a_out / a_in = 10 only): 5 %.
    EXPECT_LE(std::fabs(m_ref[k] - theory) / theory, 0.05);
  }
}

}  // namespace
}  // namespace orbita::nbody
