#pragma once
// Analytic rotation curves of the galaxy setups, for the rotation-curve plot.
#include <string>
#include <vector>

namespace orbita::galaxy {

// Circular speed of one component at the requested radii (code units).
struct RotationComponent {
  std::string name;  // "stars", "gas", "bulge", "halo", "total"
  std::vector<double> v;
};

// Analytic circular speed of each component of the galaxy that a resolved scene (TOML text, as
// stored in every snapshot's /Parameters resolved_scene_toml) describes, at radii R in code
// units, in the midplane (the discs with their sech^2 thickness, thick_disc.hpp): disc_galaxy
// (galaxy_merger: its first galaxy) gives the components present (no "gas" without gas, no "bulge"
// without a bulge) and "total" = the quadrature sum; the spheres give "halo" and "total". Empty
// when the scene's [setup] is not a galaxy setup or cannot be parsed.
std::vector<RotationComponent> analytic_rotation_curve(const std::string& resolved_scene_toml,
                                                       const std::vector<double>& R);

}  // namespace orbita::galaxy
