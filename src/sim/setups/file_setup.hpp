#pragma once
// [setup] type = "file": initial conditions from a GADGET (format 3), SWIFT or Orbita HDF5
// snapshot (docs/initial_conditions.md). Keys of [setup]:
//   path                       the file (relative to the scene's directory, or absolute)
//   length_cgs, mass_cgs,      the file's units, replacing what the file says (GADGET: /Header or
//   velocity_cgs               /Parameters UnitLength_in_cm ...; SWIFT/Orbita: /Units)
//   type2, type3               "stars" (default) or "dark_matter": GADGET's disk and bulge types
//   softening_dark_matter,     softening (kernel h, run units) of the collisionless particles
//   softening_stars            without Softenings (default: half the mean interparticle spacing
//                              inside the component's half-mass radius)
//   u                          specific internal energy (run units) of gas without InternalEnergy
//   periodic                   a periodic box [0, BoxSize)^3 (default: Orbita's Periodic, else
//   false) checkpoint                 continue from an Orbita snapshot's /Checkpoint (default true)
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "orbita/core/config.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/core/units.hpp"
#include "orbita/sim/state.hpp"
#include "orbita/sph/options.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sim {

struct FileSetup {
  std::filesystem::path path;  // the file read (the first part of a multi-file snapshot)
  sph::InitialConditions ic;   // gas, dark matter, stars in run units; ids as in the file
  PointMasses bodies;          // /PartType5
  UnitSystem file_units;       // the file's length and mass with G = 1
  UnitSystem run_units;        // the scene's [units], else file_units
  // An Orbita snapshot's /Checkpoint (orbita_step and orbita_e0 removed), with the run units
  // equal to the file's; the caller restores it only when the physics is the original's
  // (same_physics.hpp). Its /Parameters, for that check.
  std::optional<State> checkpoint;
  std::map<std::string, std::string> origin_parameters;
  std::vector<std::string> messages;  // what was assumed (default units, h, softening)
};

// Reads [setup] (path and the keys above) and the file; converts its values into the run's code
// units. Problems with keys are reported on `setup`; problems with the file throw FileError
// naming the file and the dataset or attribute.
FileSetup read_file_setup(Section setup, sph::SphOptions& o, const std::filesystem::path& scene_dir,
                          std::optional<UnitSystem> scene_units);

}  // namespace orbita::sim
