#pragma once
// The particles of a file (io::GadgetFile, file units) as Orbita's initial conditions (run units).
#include <optional>
#include <string>
#include <vector>

#include "orbita/core/collisionless.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/io/gadget_ics.hpp"
#include "orbita/sph/box.hpp"
#include "orbita/sph/gas_state.hpp"
#include "orbita/sph/options.hpp"
#include "setups/file_units.hpp"

namespace orbita::sim {

struct GasChoices {
  int dim = 3;
  std::optional<double> u;  // [setup] u, run units, for gas without InternalEnergy
};

// /PartType0 as SPH gas. h: Orbita's SmoothingLength as written; GADGET's SmoothingLength is the
// kernel's support radius (h_orbita = H / R); SWIFT's SmoothingLengths is h with support
// gamma h, gamma = 1.825742 (cubic spline in 3D, SWIFT's default kernel), so h = gamma h / R.
// Without it, h = eta (m/rho)^(1/d) from Density, else the neighbour estimate (estimates.hpp).
sph::GasState file_gas(const io::GadgetFile& f, const Conversion& c, const sph::SphOptions& o,
                       const GasChoices& choices, const sph::Box& box,
                       std::vector<std::string>& messages);

// Types 1 (dark matter), 2 and 3 (to `type2`, `type3`) and 4 (stars); softening from Softenings,
// else `softening` (run units), else default_softening (estimates.hpp) with a message.
CollisionlessParticles file_collisionless(const io::GadgetFile& f, const Conversion& c,
                                          CollisionlessType which, CollisionlessType type2,
                                          CollisionlessType type3, std::optional<double> softening,
                                          std::vector<std::string>& messages);

// /PartType5 as point masses: Orbita's Names and Radius, else "point<id>" and radius 0.
PointMasses file_bodies(const io::GadgetFile& f, const Conversion& c);

}  // namespace orbita::sim
