#include "snapshot/units_group.hpp"

namespace orbita::io {

void write_units_group(const h5::Group& root, const UnitSystem& u) {
  h5::Group g = root.create_group("Units");
  g.attr("Unit length in cgs (U_L)", u.length_cgs);
  g.attr("Unit mass in cgs (U_M)", u.mass_cgs);
  g.attr("Unit time in cgs (U_t)", u.time_cgs);
  g.attr("Unit current in cgs (U_I)", 1.0);
  g.attr("Unit temperature in cgs (U_T)", 1.0);
  g.attr("UnitLength_in_cm", u.length_cgs);  // GADGET spelling
  g.attr("UnitMass_in_g", u.mass_cgs);
  g.attr("UnitVelocity_in_cm_per_s", u.length_cgs / u.time_cgs);
  g.attr("System", u.name);
  g.attr("LengthLabel", u.length_label);
  g.attr("MassLabel", u.mass_label);
  g.attr("TimeLabel", u.time_label);
  g.attr("DisplayTimeUnit", u.display_time_label);
  g.attr("DisplayTimeUnit_in_s", u.display_time_cgs);
  g.attr("G", 1.0);
}

UnitSystem read_units_group(const h5::Group& root) {
  h5::Group g = root.open_group("Units");
  UnitSystem u;
  u.name = g.attr_string("System");
  u.length_cgs = g.attr_double("Unit length in cgs (U_L)");
  u.mass_cgs = g.attr_double("Unit mass in cgs (U_M)");
  u.time_cgs = g.attr_double("Unit time in cgs (U_t)");
  u.length_label = g.attr_string("LengthLabel");
  u.mass_label = g.attr_string("MassLabel");
  u.time_label = g.attr_string("TimeLabel");
  u.display_time_label = g.attr_string("DisplayTimeUnit");
  u.display_time_cgs = g.attr_double("DisplayTimeUnit_in_s");
  return u;
}

void write_dataset_units(const h5::Group& g, const std::string& name, Dimension d,
                         const std::string& description, const UnitSystem& u) {
  g.dataset_attr(name, "units", u.label(d));
  g.dataset_attr(name, "description", description);
  g.dataset_attr(name, "cgs_conversion", u.to_cgs(d));
  g.dataset_attr(name, "Conversion factor to CGS (not including cosmological corrections)",
                 u.to_cgs(d));
  g.dataset_attr(name, "U_L exponent", static_cast<double>(d.length));
  g.dataset_attr(name, "U_M exponent", static_cast<double>(d.mass));
  g.dataset_attr(name, "U_t exponent", static_cast<double>(d.time));
  g.dataset_attr(name, "U_I exponent", 0.0);
  g.dataset_attr(name, "U_T exponent", 0.0);
}

}  // namespace orbita::io
