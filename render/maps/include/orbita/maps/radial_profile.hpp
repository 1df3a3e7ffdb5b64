#pragma once
// Radial profiles of centred runs (setup.type sedov, toy_star, evrard, cloud): density, radial
// velocity, pressure and entropy of the gas particles against the distance from the centre, the
// binned mean over the particles, and the analytic solution where one exists (Sedov-Taylor for
// sedov, the self-similar toy star for toy_star). The data of the four panels (profile.hpp);
// orbita::render draws them as radial_profile_NNNN.png.
#include <array>
#include <cstddef>
#include <optional>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/profile.hpp"

namespace orbita::maps {

// Where a centred run's profile is taken from: the origin, where the sedov and toy_star setups
// put the blast and the star, or the gas centre of mass (evrard, cloud: collapses); radial
// velocities are relative to `velocity` (zero, or the centre-of-mass velocity).
struct ProfileCentre {
  std::array<double, 3> position{0, 0, 0}, velocity{0, 0, 0};
  bool centre_of_mass = false;
};

// True for the setups above; the centre of the snapshot's gas, or nothing when the run is not
// centred or has no gas.
bool is_centred_run(const io::Snapshot& s);
std::optional<ProfileCentre> profile_centre(const io::Snapshot& s);

struct RadialProfileOptions {
  std::size_t max_points = 20000;  // particles drawn as points: every k-th beyond this many
  int bins = 0;                    // radial bins of the mean; 0: from the particle number
};

// The panels density, radial velocity, pressure and entropy A = P / rho^gamma (gamma = eos.gamma;
// P from Pressure, or (gamma - 1) rho u), against the radius (3D distance; |x| in 1D runs).
// Collapses (evrard, cloud) span decades in radius and density: their radius, density, pressure
// and entropy are shown as log10 (said in the labels), in logarithmic radial bins; the other runs
// are linear but for the entropy of sedov (ambient 1e-5 against O(1) behind the shock). The
// binned mean is the mean of the particles' values in each bin (before any log10); the analytic
// lines cover [0, the largest radius] (none when the scene lacks a parameter they need). Throws
// InputError when the run is not centred, or the gas has no Coordinates / Density, or a
// parameter is not a number.
std::array<ProfilePanel, 4> radial_profile(const io::Snapshot& s,
                                           const RadialProfileOptions& o = {});

}  // namespace orbita::maps
