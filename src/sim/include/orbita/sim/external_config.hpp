#pragma once
// [external]: fixed external potentials (gravity/mass_model.hpp), one table or several:
//   [external]                      [[external]]            [[external]]
//   type = "hernquist"              type = "nfw"            type = "miyamoto_nagai"
//   mass = 100.0                    virial_mass = 100.0     mass = 5.0
//   scale = 30.0                    virial_radius = 200.0   a = 3.5
//                                   concentration = 10.0    b = 0.35
// Types and keys (G = 1, code units): point_mass (mass, softening), harmonic (nu), plummer and
// hernquist (mass, scale), nfw (virial_mass, virial_radius, concentration), isothermal (v0,
// core_radius), logarithmic (v0, core_radius, flattening q), miyamoto_nagai (mass, a, b).
#include "orbita/core/config.hpp"
#include "orbita/gravity/mass_model.hpp"

namespace orbita::sim {

// Reads one model table (its `type` and keys).
gravity::MassModel read_mass_model(Section s);
// Reads [external] or [[external]] (absent: no external potential).
gravity::CompositeModel read_external(Section root);

}  // namespace orbita::sim
