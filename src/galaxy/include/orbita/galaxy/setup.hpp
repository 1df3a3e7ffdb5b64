#pragma once
// The galaxy setups of a scene: [setup] type = "hernquist_sphere" | "plummer_sphere" |
// "disc_galaxy" | "galaxy_merger". Keys and defaults: docs in src/galaxy/read_params.cpp.
#include <vector>

#include "orbita/core/config.hpp"
#include "orbita/gravity/mass_model.hpp"
#include "orbita/sph/options.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::galaxy {

struct GalaxySetup {
  sph::InitialConditions ic;
  // Static components (a static halo): the caller adds them as external potentials.
  std::vector<gravity::MassModel> static_potential;
};

// Reads [setup] keys of a galaxy type and makes the particles. Reports bad keys through Section
// (file:line messages). With gas (disc galaxies with gas_fraction > 0) it sets the adiabatic EOS
// in `o` (o.eos.type = adiabatic, gamma left as read: 5/3 by default), the gas u being a key.
// Throws InputError for a type that is not a galaxy setup.
GalaxySetup make_galaxy_setup(sph::SetupType type, Section setup, sph::SphOptions& o);

}  // namespace orbita::galaxy
