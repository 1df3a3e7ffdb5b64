// A Hernquist (1990) sphere sampled from its distribution function (src/galaxy) and run with
// collisionless particles, tree gravity and individual steps stays in equilibrium for ten
// half-mass dynamical times t_dyn = sqrt(r_h^3 / (G M(r_h))) = 5.3 (M = a = 1, r_h = 2.414):
//   - the radii holding 10 %, 20 %, ..., 90 % of the (truncated) mass stay within 3 % in mass of
//     the analytic M(r) = r^2 / (r + a)^2 (the mass profile evaluated at the measured radius);
//   - the virial ratio 2K/|W| within 0.05 of 1;
//   - the total energy conserved to 1e-3.
// ORBITA_HERNQUIST_N sets the particle count (the 1e5: ctest label `long`); the
// default run in the plain suite uses 2e4 (softening scaled as N^(-1/3)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "orbita/galaxy/sphere.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {
namespace {

std::size_t particle_count() {
  const char* n = std::getenv("ORBITA_HERNQUIST_N");
  return n ? static_cast<std::size_t>(std::atof(n)) : 20000;
}

// Largest relative mass error of the 10 %..90 % radii against the analytic profile.
double mass_profile_error(const CollisionlessParticles& p, double total) {
  std::vector<std::pair<double, double>> rm;
  for (std::size_t i = 0; i < p.size(); ++i)
    rm.emplace_back(std::sqrt(p.x[i] * p.x[i] + p.y[i] * p.y[i] + p.z[i] * p.z[i]), p.m[i]);
  std::sort(rm.begin(), rm.end());
  double worst = 0, enclosed = 0;
  std::size_t k = 0;
  for (int q = 1; q <= 9; ++q) {
    const double want = 0.1 * q * total;
    while (k < rm.size() && enclosed + rm[k].second < want) enclosed += rm[k++].second;
    const double r = rm[std::min(k, rm.size() - 1)].first;
    const double analytic = r * r / ((r + 1) * (r + 1));  // M(<r) of the untruncated model
    worst = std::max(worst, std::abs(want / analytic - 1));
  }
  return worst;
}

TEST(HernquistEquilibrium, StaysInEquilibriumForTenDynamicalTimes) {
  galaxy::SphereParams sp;
  sp.n_particles = particle_count();
  sp.softening = 0.01 * std::cbrt(1e5 / static_cast<double>(sp.n_particles));
  sph::InitialConditions ic;
  ic.dark_matter = galaxy::make_sphere(sp);
  const double total = ic.dark_matter.total_mass();
  GasPhysics physics;
  physics.sph.integrator.individual_timesteps = true;
  GravityOptions g;
  g.enabled = true;
  g.tree.theta = 0.8;  // the galaxy scenes' angle: median force error 5e-4 (bench_galaxy)
  physics.gravity = g;
  GasSystem sys(physics, std::move(ic));
  const double E0 = sys.conserved().total();
  EXPECT_LT(mass_profile_error(sys.collisionless().p, total), 0.03) << "initial";
  const double t_dyn = 5.3;
  double worst_mass = 0, worst_virial = 0, worst_energy = 0;
  for (int k = 1; k <= 10; ++k) {
    sys.run_to(k * t_dyn);
    const Conserved c = sys.conserved();
    worst_mass = std::max(worst_mass, mass_profile_error(sys.collisionless().p, total));
    worst_virial = std::max(worst_virial, std::abs(2 * c.kinetic / std::abs(c.potential) - 1));
    worst_energy = std::max(worst_energy, std::abs(c.total() / E0 - 1));
  }
  RecordProperty("mass_profile_error", std::to_string(worst_mass));
  RecordProperty("virial_error", std::to_string(worst_virial));
  RecordProperty("energy_error", std::to_string(worst_energy));
  std::printf("N = %zu: mass profile %.4f, virial %.4f, energy %.2e; %llu substeps, %.3g updates\n",
              sp.n_particles, worst_mass, worst_virial, worst_energy,
              static_cast<unsigned long long>(sys.substeps()),
              static_cast<double>(sys.particle_updates()));
  EXPECT_LT(worst_mass, 0.03);
  EXPECT_LT(worst_virial, 0.05);
  EXPECT_LT(worst_energy, 1e-3);
}

}  // namespace
}  // namespace orbita::sim
