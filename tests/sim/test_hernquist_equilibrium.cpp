// A Hernquist (1990) sphere sampled from its distribution function (src/galaxy) and run with
// collisionless particles, tree gravity and individual steps stays in equilibrium for ten
// half-mass dynamical times t_dyn = sqrt(r_h^3 / (G M(r_h))) = 5.3 (M = a = 1, r_h = 2.414):
//   - the masses inside the radii that hold 10 %, 20 %, ..., 90 % of the (truncated) mass at
//     the start stay within 3 % of their start (which is checked against the analytic
//     M(<r) = r^2 / (r + a)^2 to the same 3 %);
//   - the virial ratio 2K/|W| within 0.05 of 1;
//   - the total energy conserved to 1e-3.
// ORBITA_HERNQUIST_N sets the particle count: the 1e5 (ctest label `manual`) is held
// to the bounds above over 10 dynamical times; the suite's default 1e4 (softening scaled as
// N^(-1/3): 0.022 a) runs the first 3 of them (to stay inside CI's time) and is held to the
// looser bounds its discreteness allows, 6 % in mass (the innermost radius loses mass to
// two-body relaxation and softening: measured 3.1 % after 3 times, 5.3 % after 5) and 2e-3 in
// energy (measured 5.3e-4 after 3 times, 2.4e-3 after 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "orbita/galaxy/sphere.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {
namespace {

// Dynamical times to run: the 10 at 1e5; the suite's 1e4 runs the first 3 of the same
// trajectory (ORBITA_HERNQUIST_TIMES sets another count).
int dynamical_times(std::size_t n) {
  const char* t = std::getenv("ORBITA_HERNQUIST_TIMES");
  return t ? std::atoi(t) : (n >= 100000 ? 10 : 3);
}

std::size_t particle_count() {
  const char* n = std::getenv("ORBITA_HERNQUIST_N");
  return n ? static_cast<std::size_t>(std::atof(n)) : 10000;
}

std::vector<std::pair<double, double>> radius_mass(const CollisionlessParticles& p) {
  std::vector<std::pair<double, double>> rm;
  for (std::size_t i = 0; i < p.size(); ++i)
    rm.emplace_back(std::sqrt(p.x[i] * p.x[i] + p.y[i] * p.y[i] + p.z[i] * p.z[i]), p.m[i]);
  std::sort(rm.begin(), rm.end());
  return rm;
}

// The radii holding 10 %, 20 %, ..., 90 % of the mass.
std::vector<double> quantile_radii(const CollisionlessParticles& p, double total) {
  const auto rm = radius_mass(p);
  std::vector<double> r;
  double enclosed = 0;
  std::size_t k = 0;
  for (int q = 1; q <= 9; ++q) {
    while (k + 1 < rm.size() && enclosed + rm[k].second < 0.1 * q * total)
      enclosed += rm[k++].second;
    r.push_back(rm[k].first);
  }
  return r;
}

double enclosed(const std::vector<std::pair<double, double>>& rm, double r) {
  double m = 0;
  for (const auto& [ri, mi] : rm) {
    if (ri > r) break;
    m += mi;
  }
  return m;
}

// Largest relative error of the mass inside the radii r (holding 10 %..90 % at the start)
// against `reference` (the start's masses), and of the start's against the analytic profile.
double profile_drift(const CollisionlessParticles& p, const std::vector<double>& r,
                     const std::vector<double>& reference) {
  const auto rm = radius_mass(p);
  double worst = 0;
  for (std::size_t q = 0; q < r.size(); ++q)
    worst = std::max(worst, std::abs(enclosed(rm, r[q]) / reference[q] - 1));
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
  g.tree.theta = 0.7;  // median force error 4e-4 (bench_galaxy; the scenes take 0.8)
  g.step_accuracy = 0.02;
  physics.gravity = g;
  GasSystem sys(physics, std::move(ic));
  const double E0 = sys.conserved().total();
  // The start against the analytic M(<r) = r^2/(r + a)^2 (sampling noise: 2 % at 2e4, 1 % at
  // 1e5 for the 10 % radius), then the drift of the masses inside those radii.
  const std::vector<double> r = quantile_radii(sys.collisionless().p, total);
  std::vector<double> m0;
  double worst_start = 0;
  for (int q = 1; q <= 9; ++q) {
    const double rq = r[static_cast<std::size_t>(q - 1)],
                 analytic = rq * rq / ((rq + 1) * (rq + 1));
    m0.push_back(enclosed(radius_mass(sys.collisionless().p), rq));
    worst_start = std::max(worst_start, std::abs(m0.back() / analytic - 1));
  }
  EXPECT_LT(worst_start, 0.03);
  const double t_dyn = 5.3;
  double worst_mass = 0, worst_virial = 0, worst_energy = 0;
  for (int k = 1; k <= dynamical_times(sp.n_particles); ++k) {
    sys.run_to(k * t_dyn);
    const Conserved c = sys.conserved();
    worst_mass = std::max(worst_mass, profile_drift(sys.collisionless().p, r, m0));
    worst_virial = std::max(worst_virial, std::abs(2 * c.kinetic / std::abs(c.potential) - 1));
    worst_energy = std::max(worst_energy, std::abs(c.total() / E0 - 1));
  }
  RecordProperty("mass_profile_error", std::to_string(worst_mass));
  RecordProperty("virial_error", std::to_string(worst_virial));
  RecordProperty("energy_error", std::to_string(worst_energy));
  std::printf(
      "N = %zu: start vs analytic %.4f, mass drift %.4f, virial %.4f, energy %.2e; "
      "%llu substeps, %.3g updates\n",
      sp.n_particles, worst_start, worst_mass, worst_virial, worst_energy,
      static_cast<unsigned long long>(sys.substeps()), static_cast<double>(sys.particle_updates()));
  const bool full = sp.n_particles >= 100000;
  EXPECT_LT(worst_mass, full ? 0.03 : 0.06);
  EXPECT_LT(worst_virial, 0.05);
  EXPECT_LT(worst_energy, full ? 1e-3 : 2e-3);
}

}  // namespace
}  // namespace orbita::sim
