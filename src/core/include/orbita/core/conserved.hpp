#pragma once
// The conserved quantities of a whole system at one time, one row of the run's time series.
// conserved_fields() lists them with their units and descriptions; it drives the /diagnostics
// datasets of timeseries.h5 (writer and reader), as FieldView drives the particle datasets.
#include <array>

#include "orbita/core/units.hpp"
#include "orbita/core/vec3.hpp"

namespace orbita {

struct Conserved {
  double time = 0, dt = 0;  // the row's time and the step the system takes next
  double kinetic = 0, potential = 0, thermal = 0;
  Vec3 momentum = Vec3::Zero(), angular_momentum = Vec3::Zero();  // about the origin
  double mass = 0;

  double total() const { return kinetic + potential + thermal; }
};

// One column of the time series: name, dimension, description, number of components, and how
// it is read from (and, unless derived, written into) a Conserved.
struct ConservedField {
  const char* name;
  Dimension dim;
  const char* description;
  int components;
  void (*get)(const Conserved&, double* out);
  void (*set)(Conserved&, const double* in);  // nullptr: derived from the others
};

inline const std::array<ConservedField, 8>& conserved_fields() {
  using C = Conserved;
  static const std::array<ConservedField, 8> fields{{
      {"time", dim::time, "Simulated time of the row", 1,
       [](const C& c, double* o) { o[0] = c.time; }, [](C& c, const double* v) { c.time = v[0]; }},
      {"dt", dim::time, "Time step taken", 1, [](const C& c, double* o) { o[0] = c.dt; },
       [](C& c, const double* v) { c.dt = v[0]; }},
      {"energy_kinetic", dim::energy, "Total kinetic energy", 1,
       [](const C& c, double* o) { o[0] = c.kinetic; },
       [](C& c, const double* v) { c.kinetic = v[0]; }},
      {"energy_potential", dim::energy, "Total gravitational potential energy", 1,
       [](const C& c, double* o) { o[0] = c.potential; },
       [](C& c, const double* v) { c.potential = v[0]; }},
      {"energy_thermal", dim::energy, "Total thermal energy of the gas", 1,
       [](const C& c, double* o) { o[0] = c.thermal; },
       [](C& c, const double* v) { c.thermal = v[0]; }},
      {"energy_total", dim::energy, "Kinetic + potential + thermal energy", 1,
       [](const C& c, double* o) { o[0] = c.total(); }, nullptr},
      {"momentum", dim::momentum, "Total linear momentum", 3,
       [](const C& c, double* o) {
         o[0] = c.momentum.x(), o[1] = c.momentum.y(), o[2] = c.momentum.z();
       },
       [](C& c, const double* v) { c.momentum = Vec3(v[0], v[1], v[2]); }},
      {"angular_momentum", dim::angular_momentum, "Total angular momentum about the origin", 3,
       [](const C& c, double* o) {
         o[0] = c.angular_momentum.x(), o[1] = c.angular_momentum.y(),
         o[2] = c.angular_momentum.z();
       },
       [](C& c, const double* v) { c.angular_momentum = Vec3(v[0], v[1], v[2]); }},
  }};
  return fields;
}

}  // namespace orbita
