#pragma once
// Rotation curves of galaxy runs: the circular speed v_c(r) = sqrt(G M(<r) / r) of each
// component from the particles (the spherical estimate: M(<r) the mass within distance r of the
// galaxy centre, galaxy_centre.hpp), stars, gas, dark matter, point masses and their total,
// beside analytic curves supplied by the caller (e.g. the mass models of the scene). The data of
// the plot; orbita::render draws it as rotation_curve_NNNN.png.
#include <functional>
#include <string>
#include <vector>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/galaxy_centre.hpp"

namespace orbita::maps {

// One analytic curve at the radii it was asked for: name "stars", "gas", "bulge", "halo", "total"
// (or any other), v the circular speed at each radius (code units).
struct AnalyticCurve {
  std::string name;
  std::vector<double> v;
};

// Supplies the analytic curves of a run from its resolved scene (TOML) at radii R; an empty
// function (or an empty result) draws none. Curves whose v has the wrong size are left out.
using AnalyticRotationProvider = std::function<std::vector<AnalyticCurve>(
    const std::string& resolved_scene_toml, const std::vector<double>& R)>;

struct RotationCurve {
  std::vector<double> R;  // radii (code length)
  struct Curve {
    std::string name;       // "stars", "gas", "dark matter", "point masses", "total"
    std::vector<double> v;  // at R
  };
  std::vector<Curve> measured;          // the components present, then "total" (if > 1)
  std::vector<AnalyticCurve> analytic;  // from the provider, at R
  GalaxyCentre centre;
};

struct RotationCurveOptions {
  int points = 100;  // radii, evenly spaced in (0, r_max]
  double r_max = 0;  // 0: 1.3 x the radius holding 90 % of the stellar mass (galaxy_view)
};

// G = 1 in code units (orbita/core/units.hpp). Throws InputError when the snapshot has no
// particles with Coordinates and Masses.
RotationCurve rotation_curve(const io::Snapshot& s, const RotationCurveOptions& o = {},
                             const AnalyticRotationProvider& analytic = {});

}  // namespace orbita::maps
