#include "orbita/sim/external_config.hpp"

namespace orbita::sim {

gravity::MassModel read_mass_model(Section x) {
  enum class T { point_mass, harmonic, plummer, hernquist, nfw, isothermal, logarithmic, mn };
  const T t = x.choice<T>("type", "point_mass",
                          {{"point_mass", T::point_mass},
                           {"harmonic", T::harmonic},
                           {"plummer", T::plummer},
                           {"hernquist", T::hernquist},
                           {"nfw", T::nfw},
                           {"isothermal", T::isothermal},
                           {"logarithmic", T::logarithmic},
                           {"miyamoto_nagai", T::mn}});
  const Bounds pos = Bounds::positive();
  switch (t) {
    case T::point_mass:
      return gravity::PointMassModel{x.number("mass", 1.0, pos),
                                     x.number("softening", 0.0, Bounds::non_negative())};
    case T::harmonic:
      return gravity::HarmonicModel{x.number("nu", 1.0, pos)};
    case T::plummer:
      return gravity::PlummerModel{x.number("mass", 1.0, pos), x.number("scale", 1.0, pos)};
    case T::hernquist:
      return gravity::HernquistModel{x.number("mass", 1.0, pos), x.number("scale", 1.0, pos)};
    case T::nfw:
      return gravity::NfwModel{x.number("virial_mass", pos), x.number("virial_radius", pos),
                               x.number("concentration", 10.0, pos)};
    case T::isothermal:
      return gravity::LogarithmicModel{x.number("v0", pos), x.number("core_radius", 1.0, pos), 1.0};
    case T::logarithmic:
      return gravity::LogarithmicModel{x.number("v0", pos), x.number("core_radius", 1.0, pos),
                                       x.number("flattening", 1.0, Bounds::between(0.1, 1.0))};
    case T::mn:
      return gravity::MiyamotoNagaiModel{x.number("mass", 1.0, pos), x.number("a", 1.0, pos),
                                         x.number("b", 0.1, pos)};
  }
  return gravity::PointMassModel{};
}

gravity::CompositeModel read_external(Section root) {
  gravity::CompositeModel c;
  if (root.is_array("external")) {
    for (Section s : root.array_of_tables("external")) c.parts.push_back(read_mass_model(s));
    return c;
  }
  Section x = root.section("external");
  if (x.string("type", "none") == "none") return c;
  c.parts.push_back(read_mass_model(x));
  return c;
}

}  // namespace orbita::sim
