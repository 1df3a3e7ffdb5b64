#include "orbita/core/units.hpp"

#include <cmath>

#include "orbita/core/config.hpp"

namespace orbita {

namespace {
double time_from(double l, double m) {
  return std::sqrt(l * l * l / (kGravityCgs * m));
}

void append(std::string& out, const std::string& label, int power) {
  if (power == 0) return;
  if (!out.empty()) out += " ";
  const bool compound = label.find_first_of(" /") != std::string::npos;
  // Appended piecewise: "(" + label + ")" and "^" + std::to_string(...) trip a gcc 12
  // -Wrestrict false positive.
  const bool paren = compound && power != 1;
  if (paren) out += '(';
  out += label;
  if (paren) out += ')';
  if (power != 1) {
    out += '^';
    out += std::to_string(power);
  }
}
}  // namespace

UnitSystem UnitSystem::code() {
  return UnitSystem{};
}

namespace {
// An astronomical system: G = 1 fixes time; times are shown in `display` units.
UnitSystem astronomical(std::string name, double length_cgs, std::string length_label,
                        std::string time_label, double display_cgs, std::string display_label) {
  UnitSystem u;
  u.name = std::move(name);
  u.length_cgs = length_cgs;
  u.mass_cgs = kSolarMassG;
  u.time_cgs = time_from(length_cgs, kSolarMassG);
  u.length_label = std::move(length_label);
  u.mass_label = "Msun";
  u.time_label = std::move(time_label);
  u.display_time_cgs = display_cgs;
  u.display_time_label = std::move(display_label);
  return u;
}
}  // namespace

UnitSystem UnitSystem::solar() {
  return astronomical("solar", kAuCm, "AU", "yr/2pi", kYearS, "yr");
}

UnitSystem UnitSystem::parsec() {
  return astronomical("parsec", kParsecCm, "pc", "T_pc", 1e6 * kYearS, "Myr");
}

UnitSystem UnitSystem::galactic() {
  // GADGET's kpc and 1e10 Msun; with G = 1 the time unit is 4.714 Myr and the velocity unit
  // 207.4 km/s (GADGET instead fixes km/s and takes G = 43007.1).
  UnitSystem u = astronomical("galactic", 1e3 * kParsecCm, "kpc", "T_gal", 1e6 * kYearS, "Myr");
  u.mass_cgs = 1e10 * kSolarMassG;
  u.time_cgs = time_from(u.length_cgs, u.mass_cgs);
  u.mass_label = "1e10 Msun";
  return u;
}

UnitSystem UnitSystem::custom(double length_cgs, double mass_cgs) {
  UnitSystem u;
  u.name = "custom";
  u.length_cgs = length_cgs;
  u.mass_cgs = mass_cgs;
  u.time_cgs = time_from(length_cgs, mass_cgs);
  u.length_label = "cm x " + std::to_string(length_cgs);
  u.mass_label = "g x " + std::to_string(mass_cgs);
  u.time_label = "s x " + std::to_string(u.time_cgs);
  u.display_time_cgs = u.time_cgs;
  u.display_time_label = "code time";
  return u;
}

UnitSystem UnitSystem::from_config(Section s) {
  enum class Kind { code, solar, parsec, galactic, custom };
  const Kind k = s.choice<Kind>("system", "code",
                                {{"code", Kind::code},
                                 {"solar", Kind::solar},
                                 {"parsec", Kind::parsec},
                                 {"galactic", Kind::galactic},
                                 {"custom", Kind::custom}});
  switch (k) {
    case Kind::solar:
      return solar();
    case Kind::parsec:
      return parsec();
    case Kind::galactic:
      return galactic();
    case Kind::custom:
      return custom(s.number("length_cgs", Bounds::positive()),
                    s.number("mass_cgs", Bounds::positive()));
    case Kind::code:
      break;
  }
  return code();
}

double UnitSystem::to_cgs(Dimension d) const {
  return std::pow(length_cgs, d.length) * std::pow(mass_cgs, d.mass) * std::pow(time_cgs, d.time);
}

std::string UnitSystem::label(Dimension d) const {
  std::string out;
  append(out, length_label, d.length);
  append(out, mass_label, d.mass);
  append(out, time_label, d.time);
  return out.empty() ? "1" : out;
}

}  // namespace orbita
