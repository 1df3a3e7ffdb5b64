#pragma once
// Code units with G = 1. A unit system fixes length and mass in cgs; time follows from G = 1:
// T = sqrt(L^3 / (G_cgs M)). `solar` is AU and solar mass, so T = yr/2pi (to 0.01 %).
#include <string>

namespace orbita {

class Section;

// Physical dimension as exponents of length, mass and time.
struct Dimension {
  int length = 0, mass = 0, time = 0;
};

namespace dim {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{1, 0, 0};
inline constexpr Dimension mass{0, 1, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension velocity{1, 0, -1};
inline constexpr Dimension acceleration{1, 0, -2};
inline constexpr Dimension density{-3, 1, 0};
inline constexpr Dimension pressure{-1, 1, -2};
inline constexpr Dimension specific_energy{2, 0, -2};
inline constexpr Dimension energy{2, 1, -2};
inline constexpr Dimension momentum{1, 1, -1};
inline constexpr Dimension angular_momentum{2, 1, -1};
inline constexpr Dimension frequency{0, 0, -1};
}  // namespace dim

inline constexpr double kGravityCgs = 6.67430e-8;     // cm^3 g^-1 s^-2 (CODATA 2018)
inline constexpr double kAuCm = 1.495978707e13;       // IAU 2012
inline constexpr double kSolarMassG = 1.98840987e33;  // from IAU nominal GM_sun / G
inline constexpr double kParsecCm = 3.0856775814913673e18;
inline constexpr double kYearS = 3.15576e7;  // Julian year
inline constexpr double kKmS = 1e5;          // km/s in cm/s

struct UnitSystem {
  std::string name = "code";  // "code", "solar", "parsec", "galactic", "custom"
  double length_cgs = 1.0;
  double mass_cgs = 1.0;
  double time_cgs = 1.0;
  std::string length_label = "L", mass_label = "M", time_label = "T";
  // Unit used when showing times to people (a year for solar units).
  double display_time_cgs = 1.0;
  std::string display_time_label = "code time";

  static UnitSystem code();
  static UnitSystem solar();
  static UnitSystem parsec();
  // kpc and 1e10 Msun (G = 1: time unit 4.714 Myr, velocity unit 207.4 km/s); times in Myr.
  static UnitSystem galactic();
  static UnitSystem custom(double length_cgs, double mass_cgs);
  // Reads [units] system, length_cgs, mass_cgs.
  static UnitSystem from_config(Section units);

  // Factor that turns a code value of dimension d into cgs.
  double to_cgs(Dimension d) const;
  // Human-readable unit of dimension d, e.g. "AU (yr/2pi)^-1" ("1" when dimensionless).
  std::string label(Dimension d) const;
  // Time in display units, e.g. code time -> years.
  double display_time(double t_code) const { return t_code * time_cgs / display_time_cgs; }
};

}  // namespace orbita
