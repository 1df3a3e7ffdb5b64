#include "orbita/galaxy/sphere.hpp"

#include "orbita/core/errors.hpp"
#include "orbita/galaxy/eddington.hpp"
#include "orbita/galaxy/frame.hpp"
#include "orbita/galaxy/profiles.hpp"

namespace orbita::galaxy {

gravity::MassModel sphere_model(const SphereParams& p) {
  if (p.profile == SphereProfile::hernquist) return gravity::HernquistModel{p.mass, p.scale};
  return gravity::PlummerModel{p.mass, p.scale};
}

CollisionlessParticles make_sphere(const SphereParams& p) {
  if (!(p.mass > 0 && p.scale > 0 && p.truncation > 0 && p.n_particles > 0))
    throw InputError("sphere setup: need positive mass, scale, truncation and particle count");
  const gravity::MassModel model = sphere_model(p);
  const SphericalSystem sys = self_consistent_system(model);
  EddingtonGrid grid;
  grid.r_min = 1e-4 * p.scale;
  grid.r_max = 1e4 * p.scale;
  const EddingtonDf df(sys, grid);
  Random rng(p.seed);
  CollisionlessParticles parts =
      sample_spherical(sys, df, p.n_particles, p.truncation * p.scale, rng);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    parts.id[i] = i;
    parts.eps[i] = p.softening;
  }
  to_centre_of_mass_frame(parts);
  return parts;
}

}  // namespace orbita::galaxy
