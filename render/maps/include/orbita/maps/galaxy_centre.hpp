#pragma once
// Galaxy runs (snapshots with dark matter /PartType1 or collisionless stars /PartType4): which
// particle sets they hold, and where their centre is.
#include <array>
#include <string>
#include <vector>

#include "orbita/io/snapshot.hpp"

namespace orbita::maps {

// The particle sets of a galaxy picture, in drawing order.
enum class Component { gas, stars, dark_matter };
const char* component_name(Component c);   // "gas", "stars", "dark_matter"
const char* component_title(Component c);  // "Gas", "Stars", "Dark matter"
const io::ParticleGroup& component_group(const io::Snapshot& s, Component c);

// True when the snapshot holds dark matter or collisionless stars.
bool is_galaxy(const io::Snapshot& s);
// The components with particles (and Coordinates, Masses), in the order gas, stars, dark matter.
std::vector<Component> galaxy_components(const io::Snapshot& s);

struct GalaxyCentre {
  std::array<double, 3> position{0, 0, 0};
  std::string
      method;  // "potential minimum of the stars", "shrinking-sphere centre of mass of the stars"
};

// Where a galaxy is: when the stars (else the dark matter) carry Potentials that are not all
// zero, the mass-weighted mean position of their 32 most bound particles (the potential
// minimum); otherwise their centre of mass by shrinking spheres (Power et al. 2003: the centre
// of mass of the particles within a sphere shrunk by 2.5 % per step until 1 % or 1000 of them
// remain), which escaping particles do not pull away. Falls back to the gas, then to the
// origin.
GalaxyCentre galaxy_centre(const io::Snapshot& s);

}  // namespace orbita::maps
