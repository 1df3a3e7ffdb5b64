#pragma once
// Synthetic run directories (snapshots + time series written with the io layer) for the
// render_run tests: a star and a planet on a circular orbit, optionally with a gas ball.
#include <filesystem>
#include <string>

#include "orbita/core/conserved.hpp"

namespace orbita::render::testing {

struct RunSpec {
  int snapshots = 3;
  int gas = 0;          // gas particles (a uniform ball of radius 0.5 around the star)
  int orbit_rows = 60;  // time-series rows
  // > 0: instead of the star, planet and ball, a uniform periodic box [-0.5, 0.5)^3 of
  // lattice^3 gas particles on a cubic lattice (rho = 1, h = 1.5 spacing; the snapshots' /Header
  // domain is the periodic box, so the renderer knows it) and no time series.
  int lattice = 0;
  // Lattice runs: the scene's setup.type (a centred one, e.g. "sedov", gets radial profiles; its
  // parameters are those of scenes/sedov.toml; other than "uniform", the particles move out at
  // v = 0.2 r and P = 2/3, each scattered by a deterministic noise of +-50 % and +-20 %), and with
  // `energies` a time series of gas energy rows (kinetic, thermal and potential energy all
  // varying; no orbits).
  std::string setup = "uniform";
  bool energies = false;
};

// The energy rows `energies` writes: row r of `rows` at time 0.01 r.
Conserved lattice_energy_row(int r);

// Creates (replacing) ORBITA_BINARY_DIR/render_test_out/NAME and returns it.
std::filesystem::path make_run(const std::string& name, const RunSpec& spec);

}  // namespace orbita::render::testing
