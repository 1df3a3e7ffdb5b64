#include "lattice_runs.hpp"

#include "orbita/core/particles.hpp"
#include "orbita/io/snapshot.hpp"

namespace orbita::maps::testing {

Domain periodic_domain(const Lattice& l) {
  Domain d;
  d.lo = l.lo, d.hi = l.hi();
  d.periodic = {true, true, true};
  return d;
}

std::filesystem::path write_lattice_run(
    const std::string& name, const Lattice& l, const Domain& domain,
    const std::vector<std::pair<std::string, std::string>>& parameters) {
  const auto dir = std::filesystem::path(ORBITA_BINARY_DIR) / "maps_test_out" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  GasParticles gas;
  gas.resize(std::size_t(l.n[0]) * l.n[1] * l.n[2]);
  std::size_t q = 0;
  for (int i = 0; i < l.n[0]; ++i)
    for (int j = 0; j < l.n[1]; ++j)
      for (int k = 0; k < l.n[2]; ++k, ++q) {
        gas.id[q] = q + 1;
        gas.x[q] = l.lo[0] + (i + 0.5) * l.d;
        gas.y[q] = l.lo[1] + (j + 0.5) * l.d;
        gas.z[q] = l.lo[2] + (k + 0.5) * l.d;
        gas.m[q] = l.d * l.d * l.d;
        gas.rho[q] = 1.0;
        gas.h[q] = 1.5 * l.d;
        gas.u[q] = 1.0;
        gas.P[q] = 2.0 / 3.0;
      }
  io::SnapshotContent s;
  s.parameters = parameters;
  if (s.parameters.empty()) s.parameters = {{"sph.kernel", "\"cubic\""}};
  s.domain = domain;
  s.gas = gas.view();
  const auto path = io::snapshot_path(dir, 0);
  io::write_snapshot(path, s);
  return path;
}

}  // namespace orbita::maps::testing
