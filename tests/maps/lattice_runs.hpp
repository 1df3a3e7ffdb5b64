#pragma once
// Snapshot files of gas on a cubic lattice (written with the io layer), for the tests of the run
// scan and of the gas maps of a snapshot.
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "orbita/core/domain.hpp"

namespace orbita::maps::testing {

// n[0] x n[1] x n[2] particles on a cubic lattice of spacing d filling [lo, lo + n d): rho = 1,
// m = d^3, h = 1.5 d, u = 1.
struct Lattice {
  std::array<int, 3> n{16, 16, 16};
  double d = 1.0 / 16;
  std::array<double, 3> lo{-0.5, -0.5, -0.5};
  std::array<double, 3> hi() const {
    return {lo[0] + n[0] * d, lo[1] + n[1] * d, lo[2] + n[2] * d};
  }
};

// The lattice's box, periodic on every axis.
Domain periodic_domain(const Lattice& l);

// Creates (replacing) ORBITA_BINARY_DIR/maps_test_out/NAME with snapshot_0000.h5 of the lattice,
// whose /Header records `domain` and whose scene has `parameters` (sph.kernel = "cubic" unless
// given). Returns the snapshot's path.
std::filesystem::path write_lattice_run(
    const std::string& name, const Lattice& l, const Domain& domain,
    const std::vector<std::pair<std::string, std::string>>& parameters = {});

}  // namespace orbita::maps::testing
