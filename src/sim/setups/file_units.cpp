#include "setups/file_units.hpp"

#include <cmath>

namespace orbita::sim {

UnitSystem file_unit_system(const io::GadgetFile& f) {
  if (f.orbita_units && f.orbita_units->length_cgs == f.units.length_cgs &&
      f.orbita_units->mass_cgs == f.units.mass_cgs)
    return *f.orbita_units;
  UnitSystem u = UnitSystem::custom(f.units.length_cgs, f.units.mass_cgs);
  u.name = "file";
  if (f.units.length_cgs == io::kGadgetLengthCgs && f.units.mass_cgs == io::kGadgetMassCgs) {
    u.length_label = "kpc";
    u.mass_label = "1e10 Msun";
    u.time_label = "T_gal";
    u.display_time_cgs = 1e6 * kYearS;
    u.display_time_label = "Myr";
  }
  return u;
}

bool Conversion::identity() const {
  return length == 1 && mass == 1 && velocity == 1 && specific_energy == 1 && density == 1;
}

Conversion conversion(const io::FileUnits& file, const UnitSystem& run) {
  Conversion c;
  const double run_velocity = run.length_cgs / run.time_cgs;
  c.length = file.length_cgs / run.length_cgs;
  c.mass = file.mass_cgs / run.mass_cgs;
  c.velocity = file.velocity_cgs / run_velocity;
  c.specific_energy = c.velocity * c.velocity;
  c.density = c.mass / (c.length * c.length * c.length);
  c.time = (file.length_cgs / file.velocity_cgs) / run.time_cgs;
  return c;
}

}  // namespace orbita::sim
