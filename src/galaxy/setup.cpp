#include "orbita/galaxy/setup.hpp"

#include "orbita/core/errors.hpp"
#include "orbita/galaxy/frame.hpp"
#include "read_params.hpp"

namespace orbita::galaxy {

namespace {

GalaxySetup sphere_setup(Section& s, SphereProfile profile) {
  const SphereParams p = read_sphere(s, profile);
  GalaxySetup out;
  out.ic.dim = 3;
  out.ic.dark_matter = make_sphere(p);
  const double L = 2 * p.truncation * p.scale;
  out.ic.box = sph::Box{{-L, -L, -L}, {L, L, L}, {false, false, false}};
  return out;
}

}  // namespace

GalaxySetup make_galaxy_setup(sph::SetupType type, Section setup, sph::SphOptions& o) {
  switch (type) {
    case sph::SetupType::hernquist_sphere:
      return sphere_setup(setup, SphereProfile::hernquist);
    case sph::SetupType::plummer_sphere:
      return sphere_setup(setup, SphereProfile::plummer);
    case sph::SetupType::disc_galaxy:
      return make_disc_galaxy(read_disc_galaxy(setup, 100000), o);
    case sph::SetupType::galaxy_merger:
      return make_merger(read_merger(setup), o);
    default:
      throw InputError("make_galaxy_setup: [setup] type is not a galaxy setup");
  }
}

}  // namespace orbita::galaxy
