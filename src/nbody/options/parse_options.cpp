// [nbody] keys -> Options.
#include <algorithm>
#include <array>

#include "orbita/nbody/options.hpp"

namespace orbita::nbody {

namespace {
// Orders of the symplectic correctors of Wisdom, Holman & Touma (1996) that are implemented.
constexpr std::array<int, 6> kCorrectorOrders = {0, 3, 5, 7, 11, 17};
}  // namespace

Options parse_options(Section s) {
  Options o;
  o.integrator = s.choice<IntegratorKind>("integrator", "wh",
                                          {{"wh", IntegratorKind::wh},
                                           {"ias15", IntegratorKind::ias15},
                                           {"leapfrog", IntegratorKind::leapfrog},
                                           {"hybrid", IntegratorKind::hybrid}});
  // The hybrid (TRACE) always splits in democratic heliocentric coordinates.
  const bool hybrid = o.integrator == IntegratorKind::hybrid;
  o.coordinates =
      s.choice<Coordinates>("coordinates", hybrid ? "democratic_heliocentric" : "jacobi",
                            {{"jacobi", Coordinates::jacobi},
                             {"democratic_heliocentric", Coordinates::democratic_heliocentric}});
  if (hybrid && o.coordinates != Coordinates::democratic_heliocentric) {
    s.report("coordinates", "the hybrid integrator works in democratic heliocentric coordinates");
    o.coordinates = Coordinates::democratic_heliocentric;
  }
  if (o.integrator == IntegratorKind::wh && o.coordinates == Coordinates::jacobi)
    o.splitting =
        s.choice<Splitting>("splitting", "dkd", {{"dkd", Splitting::dkd}, {"kdk", Splitting::kdk}});
  if (o.integrator == IntegratorKind::wh && o.coordinates == Coordinates::jacobi)
    o.kernel = s.choice<Kernel>(
        "kernel", "standard",
        {{"standard", Kernel::standard}, {"modified_kick", Kernel::modified_kick}});
  o.dt = s.number("dt", 0.0, Bounds::non_negative());
  if (o.dt == 0.0 && o.integrator != IntegratorKind::ias15) {
    s.report("dt", "a fixed-step integrator needs dt > 0");
    o.dt = 1.0;  // reading goes on; the scene is refused at the end
  }
  o.corrector = static_cast<int>(s.integer("corrector", 0, Bounds::between(0, 17)));
  if (std::find(kCorrectorOrders.begin(), kCorrectorOrders.end(), o.corrector) ==
      kCorrectorOrders.end())
    s.report("corrector", "must be one of 0, 3, 5, 7, 11, 17");
  else if (o.corrector != 0 && o.integrator != IntegratorKind::wh)
    s.report("corrector", "correctors apply to the Wisdom-Holman integrator only (not the hybrid)");
  else if (o.corrector != 0 && o.coordinates != Coordinates::jacobi)
    s.report("corrector", "symplectic correctors are only defined for Jacobi coordinates");
  if (s.has_problems()) o.corrector = 0;
  // Keys that only mean something for some integrators are read only for those, so that the
  // resolved configuration shows what was used (and a stray key is reported as unknown).
  if (o.integrator == IntegratorKind::hybrid)
    o.encounter_hill_radii = s.number("encounter_hill_radii", 3.0, Bounds::positive());
  if (o.integrator == IntegratorKind::ias15 || o.integrator == IntegratorKind::hybrid)
    o.epsilon = s.number("epsilon", 1e-9, Bounds::positive());
  o.ejection_distance = s.number("ejection_distance", 0.0, Bounds::non_negative());
  return o;
}

}  // namespace orbita::nbody
