// Surface density maps of collisionless particles (surface_density.hpp, galaxy_maps.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "orbita/maps/galaxy_maps.hpp"
#include "orbita/maps/knn_smoothing.hpp"
#include "orbita/maps/surface_density.hpp"
#include "orbita/test_support/galaxy_samples.hpp"

namespace orbita::maps {
namespace {

using test_support::exponential_disc;
using test_support::exponential_disc_sigma;

struct DiscMap {
  CollisionlessParticles p;
  Map2D map;
};

// 1e5 particles of an exponential disc (M = 1, R_d = 1, z_0 = 0.1), face-on on 256^2 pixels over
// [-6, 6]^2 with k = 32 smoothing lengths and the cubic kernel.
const DiscMap& disc_map() {
  static const DiscMap d = [] {
    DiscMap out;
    out.p = exponential_disc(100000, 1.0, 1.0, 0.1, 11);
    const ProjectedKernel k(kernels::KernelKind::cubic);
    const ParticleGroupView g = out.p.view(CollisionlessType::stars);
    const std::vector<double> h = knn_smoothing_lengths(g, k.radius());
    PlaneSpec plane;
    plane.nx = plane.ny = 256;
    plane.x0 = plane.y0 = -6, plane.x1 = plane.y1 = 6;
    out.map = surface_density(collisionless_sample(g, h, Axis::z), plane, k);
    return out;
  }();
  return d;
}

// The mean of the pixels in annuli 0.5 R_d wide between 1 and 4 R_d against the analytic
// Sigma(R) averaged over the same pixels: within 5 % (Poisson noise 2-3 % per annulus at 4 R_d,
// kernel smoothing bias ~1 %).
TEST(SurfaceDensity, ExponentialDiscMatchesSigmaInAnnuli) {
  const Map2D& m = disc_map().map;
  for (double r0 = 1.0; r0 < 4.0 - 1e-9; r0 += 0.5) {
    double got = 0, want = 0;
    int count = 0;
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const double x = m.x0 + (i + 0.5) * m.dx(), y = m.y0 + (j + 0.5) * m.dy();
        const double R = std::hypot(x, y);
        if (R < r0 || R >= r0 + 0.5) continue;
        got += m.at(i, j), want += exponential_disc_sigma(R, 1.0, 1.0), ++count;
      }
    ASSERT_GT(count, 100);
    EXPECT_NEAR(got / want, 1.0, 0.05) << "annulus " << r0 << " .. " << r0 + 0.5;
    std::printf("R = %.1f .. %.1f R_d: map / analytic Sigma = %.4f\n", r0, r0 + 0.5, got / want);
  }
}

// The map's integral is the mass of the particles inside the frame: exactly (to rounding) the
// kernel mass inside it, so against the particles whose centres lie inside only the kernels
// straddling the edge differ (1.7 % of the mass lies beyond 6 R_d): within 1e-3. A frame
// holding every kernel whole gets the total mass to rounding.
TEST(SurfaceDensity, MapIntegralIsTheMassInTheFrame) {
  const DiscMap& d = disc_map();
  double inside = 0;
  for (std::size_t i = 0; i < d.p.size(); ++i)
    if (std::abs(d.p.x[i]) < 6 && std::abs(d.p.y[i]) < 6) inside += d.p.m[i];
  EXPECT_NEAR(d.map.integral() / inside, 1.0, 1e-3);
  std::printf("map integral / mass inside the frame - 1 = %.2e\n", d.map.integral() / inside - 1);

  const CollisionlessParticles p = exponential_disc(2000, 1.0, 1.0, 0.1, 3);
  const ProjectedKernel k(kernels::KernelKind::cubic);
  const ParticleGroupView g = p.view(CollisionlessType::stars);
  const std::vector<double> h = knn_smoothing_lengths(g, k.radius());
  double reach = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    reach = std::max(reach, std::max(std::abs(p.x[i]), std::abs(p.y[i])) + k.radius() * h[i]);
  PlaneSpec all;
  all.nx = all.ny = 128;
  all.x0 = all.y0 = -reach * 1.01, all.x1 = all.y1 = reach * 1.01;
  const Map2D m = surface_density(collisionless_sample(g, h, Axis::z), all, k);
  EXPECT_NEAR(m.integral(), p.total_mass(), 1e-10);
}

}  // namespace
}  // namespace orbita::maps
