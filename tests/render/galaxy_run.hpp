#pragma once
// Synthetic galaxy run directories for the render tests (G = 1, galactic units): a Hernquist
// dark-matter halo, an exponential stellar disc and a thinner, wider gas disc (with SPH
// smoothing lengths and densities), rotating rigidly between snapshots so frames differ.
#include <cstddef>
#include <filesystem>
#include <string>

namespace orbita::render::testing {

struct GalaxySpec {
  int snapshots = 2;
  std::size_t dark_matter = 4000, stars = 4000, gas = 2000;
  double halo_mass = 10, halo_a = 3;                 // Hernquist
  double disc_mass = 1, disc_rd = 1, disc_z0 = 0.1;  // stars
  double gas_mass = 0.2, gas_rd = 1.6, gas_z0 = 0.05;
};

// Creates (replacing) ORBITA_BINARY_DIR/render_test_out/NAME and returns it.
std::filesystem::path make_galaxy_run(const std::string& name, const GalaxySpec& spec);

}  // namespace orbita::render::testing
