#pragma once
// The /Units group (SWIFT names, cgs factors) and the per-dataset units attributes.
#include <string>

#include "h5/h5.hpp"
#include "orbita/core/units.hpp"

namespace orbita::io {

void write_units_group(const h5::Group& root, const UnitSystem& u);
UnitSystem read_units_group(const h5::Group& root);

// Attributes `units`, `description`, `cgs_conversion` and SWIFT's `U_L/U_M/U_t exponent` and
// "Conversion factor to CGS (not including cosmological corrections)" on dataset `name`.
void write_dataset_units(const h5::Group& g, const std::string& name, Dimension d,
                         const std::string& description, const UnitSystem& u);

}  // namespace orbita::io
