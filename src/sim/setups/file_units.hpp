#pragma once
// The run's units for a file setup and the factors that take the file's values into them.
#include <optional>

#include "orbita/core/units.hpp"
#include "orbita/io/gadget_ics.hpp"

namespace orbita::sim {

// The file's length and mass as a G = 1 unit system (Orbita's own /Units as written; labelled
// kpc, 1e10 Msun when they are GADGET's defaults).
UnitSystem file_unit_system(const io::GadgetFile& f);

// Multiply a file value by these to get run code units. Exactly 1 when the units agree (time,
// (L/V)/T, only to round-off: it is not part of identity()).
struct Conversion {
  double length = 1, mass = 1, velocity = 1, specific_energy = 1, density = 1, time = 1;
  bool identity() const;
};
Conversion conversion(const io::FileUnits& file, const UnitSystem& run);

}  // namespace orbita::sim
