// A disc galaxy in a static halo (issue 15): a stellar disc (galactic units: 2.5e10 Msun,
// R_d = 3 kpc, z0 = 0.3 kpc, Q = 1.5, bulge 1e10 Msun, no gas) in a static Hernquist halo
// (1e12 Msun, a = 15 kpc) is run for 1 Gyr (212 time units); its surface density in the annuli
// 1-2, 2-3 and 3-4 R_d stays within 10 % of the start. The disc is sub-maximal (v_max /
// sqrt(G M_d / R_d) ~ 1.4, above Efstathiou, Lake & Negroponte's 1.1): the scene's default
// disc (5e10 Msun in a halo of a = 30 kpc, ratio ~0.9) is bar-unstable and redistributes its
// mass within a Gyr (measured: -24 % inside 1-2 R_d, +24 % in 3-4 R_d), as such discs do.
// ORBITA_STATIC_DISC_N sets the particle count (default 20,000). At 4,000 the disc's discreteness
// spreads it by more than that in a Gyr (measured: -8.6 %, -2.5 %, +12.0 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "orbita/galaxy/disc_galaxy.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {
namespace {

// Stellar disc mass in the annuli [k, k+1) R_d: the disc's stars are the first n_disc stars
// (the bulge's follow), an order the driver keeps.
std::vector<double> annulus_masses(const CollisionlessSet& c, double Rd, std::size_t n_disc) {
  std::vector<double> m(3, 0.0);
  std::size_t seen = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.star[i] || seen++ >= n_disc) continue;
    const double R = std::hypot(c.p.x[i], c.p.y[i]) / Rd;
    if (R >= 1 && R < 4) m[static_cast<std::size_t>(R) - 1] += c.p.m[i];
  }
  return m;
}

// Minutes of run: ctest label `manual` (tests/CMakeLists.txt), not in the plain suite.
TEST(StaticHaloDisc, DISABLED_SurfaceDensityKeptForOneGyr) {
  galaxy::DiscGalaxyParams p;
  p.gas_fraction = 0;
  p.disc_mass = 2.5;
  p.halo_scale = 15.0;
  p.halo = galaxy::HaloKind::static_potential;
  const char* n = std::getenv("ORBITA_STATIC_DISC_N");
  p.n_particles = n ? static_cast<std::size_t>(std::atof(n)) : 20000;
  GasPhysics physics;
  galaxy::GalaxySetup g = galaxy::make_disc_galaxy(p, physics.sph);
  physics.external.parts = g.static_potential;
  physics.sph.integrator.individual_timesteps = true;
  GravityOptions grav;
  grav.enabled = true;
  grav.tree.theta = 0.8;
  physics.gravity = grav;
  const std::size_t n_disc = galaxy::split_particles(p).disc;
  GasSystem sys(physics, std::move(g.ic));
  const auto m0 = annulus_masses(sys.collisionless(), p.disc_scale_length, n_disc);
  const double E0 = sys.conserved().total();
  const double gyr = 1e3 / 4.714;  // time units (4.714 Myr)
  sys.run_to(gyr);
  const auto m1 = annulus_masses(sys.collisionless(), p.disc_scale_length, n_disc);
  double worst = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_GT(m0[k], 0.0);
    worst = std::max(worst, std::abs(m1[k] / m0[k] - 1));
    std::printf("annulus %zu-%zu R_d: %.4f -> %.4f (%+.1f %%)\n", k + 1, k + 2, m0[k], m1[k],
                100 * (m1[k] / m0[k] - 1));
  }
  std::printf("|dE/E| = %.2e after 1 Gyr\n", std::abs(sys.conserved().total() / E0 - 1));
  EXPECT_LT(worst, 0.10);
  EXPECT_LT(std::abs(sys.conserved().total() / E0 - 1), 1e-2);
}

}  // namespace
}  // namespace orbita::sim
