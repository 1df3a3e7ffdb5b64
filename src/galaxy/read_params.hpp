#pragma once
// Reading the galaxy setups' [setup] keys (read_params.cpp lists them with their defaults).
#include "orbita/core/config.hpp"
#include "orbita/galaxy/merger.hpp"
#include "orbita/galaxy/sphere.hpp"

namespace orbita::galaxy {

SphereParams read_sphere(Section& s, SphereProfile profile);
DiscGalaxyParams read_disc_galaxy(Section& s, std::size_t default_particles);
MergerParams read_merger(Section& s);

}  // namespace orbita::galaxy
