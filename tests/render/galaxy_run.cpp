#include "galaxy_run.hpp"

#include <cmath>
#include <numbers>

#include "orbita/core/particles.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/maps/knn_smoothing.hpp"
#include "orbita/test_support/galaxy_samples.hpp"

namespace orbita::render::testing {
namespace {

// Turns positions and velocities of p about z by angle `a`.
void rotate(std::vector<double>& x, std::vector<double>& y, double a) {
  const double c = std::cos(a), s = std::sin(a);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double u = x[i], v = y[i];
    x[i] = c * u - s * v, y[i] = s * u + c * v;
  }
}
void rotate(CollisionlessParticles& p, double a) {
  rotate(p.x, p.y, a);
  rotate(p.vx, p.vy, a);
}

// The gas disc as SPH particles: h from 50 neighbours (cubic kernel, support 2 h), density the
// kernel estimate 50 m / ((4/3) pi (2 h)^3).
GasParticles gas_disc(const CollisionlessParticles& c) {
  GasParticles gas;
  gas.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    gas.id[i] = c.id[i];
    gas.x[i] = c.x[i], gas.y[i] = c.y[i], gas.z[i] = c.z[i];
    gas.vx[i] = c.vx[i], gas.vy[i] = c.vy[i], gas.vz[i] = c.vz[i];
    gas.m[i] = c.m[i];
    gas.u[i] = 0.01;
  }
  const std::vector<double> h = maps::knn_smoothing_lengths(gas.x, gas.y, gas.z, 2.0, 50);
  for (std::size_t i = 0; i < c.size(); ++i) {
    gas.h[i] = h[i];
    gas.rho[i] = 50 * gas.m[i] / (4.0 / 3 * std::numbers::pi * std::pow(2 * h[i], 3));
    gas.P[i] = 2.0 / 3 * gas.rho[i] * gas.u[i];
  }
  return gas;
}

}  // namespace

std::filesystem::path make_galaxy_run(const std::string& name, const GalaxySpec& g) {
  const auto dir = std::filesystem::path(ORBITA_BINARY_DIR) / "render_test_out" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const double M = g.halo_mass, a = g.halo_a;
  auto halo_mass = [M, a](double r) { return M * r * r / ((r + a) * (r + a)); };
  CollisionlessParticles dm = test_support::hernquist_sphere(g.dark_matter, M, a, 1, 30);
  CollisionlessParticles stars = test_support::exponential_disc(
      g.stars, g.disc_mass, g.disc_rd, g.disc_z0, 2, halo_mass, 1 + g.dark_matter);
  const CollisionlessParticles gas0 = test_support::exponential_disc(
      g.gas, g.gas_mass, g.gas_rd, g.gas_z0, 3, halo_mass, 1 + g.dark_matter + g.stars);
  const GasParticles gas_start = gas_disc(gas0);
  for (int k = 0; k < g.snapshots; ++k) {
    GasParticles gas = gas_start;
    const double angle = 0.3 * k;
    rotate(gas.x, gas.y, angle);
    rotate(gas.vx, gas.vy, angle);
    CollisionlessParticles s = stars;
    rotate(s, angle);
    io::SnapshotContent c;
    c.time = 10.0 * k;
    c.index = std::size_t(k);
    c.units = UnitSystem::galactic();
    c.parameters = {{"sph.kernel", "\"cubic\""}, {"setup.type", "\"galaxy\""}};
    c.scene_toml = "[setup]\ntype = \"galaxy\"\n";
    if (g.gas > 0) c.gas = gas.view();
    if (g.dark_matter > 0) c.dark_matter = dm.view(CollisionlessType::dark_matter);
    if (g.stars > 0) c.stars = s.view(CollisionlessType::stars);
    io::write_snapshot(io::snapshot_path(dir, std::size_t(k)), c);
  }
  return dir;
}

}  // namespace orbita::render::testing
