#include "orbita/galaxy/rotation_curve.hpp"

#include <cmath>

#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/galaxy/disc_model.hpp"
#include "read_params.hpp"

namespace orbita::galaxy {

namespace {

std::vector<RotationComponent> disc_curve(const DiscGalaxyParams& p, const std::vector<double>& R) {
  std::vector<RotationComponent> out{
      {"stars", {}}, {"gas", {}}, {"bulge", {}}, {"halo", {}}, {"total", {}}};
  const GalaxyModel m(p);
  for (double r : R) {
    const CircularSpeeds2 c = circular_speeds2(m, r);
    const double v2[5] = {c.stars, c.gas, c.bulge, c.halo, c.total()};
    for (int k = 0; k < 5; ++k) out[k].v.push_back(std::sqrt(v2[k]));
  }
  std::vector<RotationComponent> present;
  const bool has[5] = {p.stellar_disc_mass() > 0, p.gas_mass() > 0, p.bulge_mass > 0, true, true};
  for (int k = 0; k < 5; ++k)
    if (has[k]) present.push_back(std::move(out[k]));
  return present;
}

std::vector<RotationComponent> sphere_curve(const SphereParams& p, const std::vector<double>& R) {
  RotationComponent halo{"halo", {}};
  for (double r : R) halo.v.push_back(gravity::circular_velocity(sphere_model(p), r));
  RotationComponent total{"total", halo.v};
  return {halo, total};
}

}  // namespace

std::vector<RotationComponent> analytic_rotation_curve(const std::string& resolved_scene_toml,
                                                       const std::vector<double>& R) {
  try {
    Config cfg = Config::parse(resolved_scene_toml, "resolved_scene_toml");
    Section s = cfg.root().section("setup");
    switch (sph::read_setup_type(s)) {
      case sph::SetupType::hernquist_sphere:
        return sphere_curve(read_sphere(s, SphereProfile::hernquist), R);
      case sph::SetupType::plummer_sphere:
        return sphere_curve(read_sphere(s, SphereProfile::plummer), R);
      case sph::SetupType::disc_galaxy:
        return disc_curve(read_disc_galaxy(s, 100000), R);
      case sph::SetupType::galaxy_merger:
        return disc_curve(read_merger(s).galaxy, R);
      default:
        return {};
    }
  } catch (const InputError&) {
    return {};
  }
}

}  // namespace orbita::galaxy
