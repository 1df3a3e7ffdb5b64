#include "run_fixtures.hpp"

#include <cmath>
#include <random>

#include "orbita/core/particles.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"

namespace orbita::render::testing {
namespace {

// lattice^3 particles on a cubic lattice filling [-0.5, 0.5)^3, rho = 1, h = 1.5 spacing, in
// snapshots whose /Header domain is that periodic box.
void write_lattice_snapshots(const std::filesystem::path& dir, const RunSpec& spec,
                             const UnitSystem& units) {
  const int n = spec.lattice;
  const double d = 1.0 / n;
  GasParticles gas;
  gas.resize(std::size_t(n) * n * n);
  std::size_t q = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k, ++q) {
        gas.id[q] = q + 1;
        gas.x[q] = -0.5 + (i + 0.5) * d, gas.y[q] = -0.5 + (j + 0.5) * d;
        gas.z[q] = -0.5 + (k + 0.5) * d;
        gas.m[q] = d * d * d;
        gas.rho[q] = 1.0;
        gas.h[q] = 1.5 * d;
        gas.u[q] = 1.0;
        gas.P[q] = 2.0 / 3.0;
        if (spec.setup != "uniform") {
          // Scattered (deterministically) about an outflow v = 0.2 r and about P = 2/3, so that
          // the particles of a radial profile show around its binned mean; rho stays 1.
          const double noise = std::sin(12.9898 * double(q) + 0.5);
          const double f = 0.2 * (1 + 0.5 * noise);
          gas.vx[q] = f * gas.x[q], gas.vy[q] = f * gas.y[q], gas.vz[q] = f * gas.z[q];
          gas.P[q] = 2.0 / 3.0 * (1 + 0.2 * noise);
        }
      }
  for (int k = 0; k < spec.snapshots; ++k) {
    io::SnapshotContent s;
    s.time = 0.1 * k;
    s.index = std::size_t(k);
    s.units = units;
    s.parameters = {{"sph.kernel", "\"cubic\""},
                    {"setup.type", "\"" + spec.setup + "\""},
                    {"eos.gamma", "1.6666666666666667"},
                    {"setup.energy", "1.0"},
                    {"setup.rho", "1.0"},
                    {"setup.pressure", "1e-5"}};
    s.domain.lo = {-0.5, -0.5, -0.5}, s.domain.hi = {0.5, 0.5, 0.5};
    s.domain.periodic = {true, true, true};
    s.gas = gas.view();
    io::write_snapshot(io::snapshot_path(dir, std::size_t(k)), s);
  }
}

// A uniform ball of `count` particles of radius 0.5 around the origin, total mass 1e-3, rotating
// about z, with u = 1 + x.
GasParticles gas_ball(int count) {
  GasParticles gas;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> c(-0.5, 0.5);
  gas.resize(count);
  const double mass = 1e-3 / count, volume = 4.0 / 3.0 * M_PI * 0.125;
  for (int i = 0; i < count;) {
    const double x = c(rng), y = c(rng), z = c(rng);
    if (x * x + y * y + z * z > 0.25) continue;
    gas.id[i] = i + 10;
    gas.x[i] = x, gas.y[i] = y, gas.z[i] = z;
    gas.vx[i] = -y, gas.vy[i] = x;
    gas.m[i] = mass;
    gas.rho[i] = 1e-3 / volume;
    gas.h[i] = 1.2 * std::cbrt(mass / gas.rho[i]);
    gas.u[i] = 1.0 + x;
    gas.P[i] = 2.0 / 3.0 * gas.rho[i] * gas.u[i];
    ++i;
  }
  return gas;
}

// The planet on its circular orbit (a = 1, period 2 pi), and a slowly drifting energy and
// angular momentum.
void write_timeseries(const std::filesystem::path& dir, const RunSpec& spec,
                      const UnitSystem& units) {
  const double period = 2 * M_PI;  // a = 1, M = 1, G = 1
  io::TimeseriesWriter ts(dir / "timeseries.h5", units, {"star", "planet"}, "");
  for (int r = 0; r < spec.orbit_rows; ++r) {
    const double t = period * r / (spec.orbit_rows - 1);
    io::OrbitsRow o;
    o.time = t;
    o.position = {Vec3::Zero(), Vec3(std::cos(t), std::sin(t), 0)};
    o.velocity = {Vec3::Zero(), Vec3(-std::sin(t), std::cos(t), 0)};
    o.semi_major_axis = {0, 1};
    o.eccentricity = {0, 0.01 + 0.001 * std::sin(t)};
    ts.append(o);
    Conserved d;
    d.time = t;
    d.kinetic = -0.5e-3 * (1 + 1e-8 * r * r);
    d.angular_momentum = Vec3(0, 0, 1e-3 * (1 + 1e-13 * r));
    ts.append(d);
  }
  ts.flush();
}

}  // namespace

Conserved lattice_energy_row(int r) {
  Conserved d;
  d.time = 0.01 * r;
  d.kinetic = 0.5 * std::sin(0.1 * r) * std::sin(0.1 * r);
  d.thermal = 1.0 + 0.3 * std::cos(0.1 * r);
  d.potential = -1.2 - 0.2 * std::sin(0.05 * r);
  d.mass = 1.0;
  return d;
}

std::filesystem::path make_run(const std::string& name, const RunSpec& spec) {
  const auto dir = std::filesystem::path(ORBITA_BINARY_DIR) / "render_test_out" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const UnitSystem units = UnitSystem::solar();
  if (spec.lattice > 0) {
    write_lattice_snapshots(dir, spec, units);
    if (spec.energies) {
      io::TimeseriesWriter ts(dir / "timeseries.h5", units, {}, "");
      for (int r = 0; r < 50; ++r) ts.append(lattice_energy_row(r));
      ts.flush();
    }
    return dir;
  }
  const GasParticles gas = spec.gas > 0 ? gas_ball(spec.gas) : GasParticles{};
  write_timeseries(dir, spec, units);
  const double period = 2 * M_PI;
  for (int k = 0; k < spec.snapshots; ++k) {
    const double t = period * k / std::max(1, spec.snapshots - 1);
    PointMasses pm;
    pm.add("star", 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
    pm.add("planet", 1e-3, 0.0, Vec3(std::cos(t), std::sin(t), 0),
           Vec3(-std::sin(t), std::cos(t), 0));
    io::SnapshotContent s;
    s.time = t;
    s.step = std::uint64_t(100 * k);
    s.index = std::size_t(k);
    s.units = units;
    if (spec.gas > 0) s.parameters = {{"sph.kernel", "\"cubic\""}};
    s.gas = gas.view();
    s.points = pm.view();
    s.point_names = pm.name;
    io::write_snapshot(io::snapshot_path(dir, std::size_t(k)), s);
  }
  return dir;
}

}  // namespace orbita::render::testing
