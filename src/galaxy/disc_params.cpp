#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/galaxy/disc_galaxy.hpp"

namespace orbita::galaxy {

double DiscGalaxyParams::halo_truncation() const {
  if (halo_truncation_radius > 0) return halo_truncation_radius;
  return halo_profile == HaloProfile::hernquist ? 10 * halo_scale : virial_radius;
}

gravity::MassModel halo_model(const DiscGalaxyParams& p) {
  if (p.halo_profile == HaloProfile::hernquist)
    return gravity::HernquistModel{p.halo_mass, p.halo_scale};
  return gravity::NfwModel{p.halo_mass, p.virial_radius, p.concentration};
}

gravity::HernquistModel bulge_model(const DiscGalaxyParams& p) {
  return {p.bulge_mass, p.bulge_scale};
}

ParticleSplit split_particles(const DiscGalaxyParams& p) {
  const double w[4] = {p.halo == HaloKind::live ? p.weight_halo : 0.0,
                       p.stellar_disc_mass() > 0 ? p.weight_disc : 0.0,
                       p.gas_mass() > 0 ? p.weight_gas : 0.0,
                       p.bulge_mass > 0 ? p.weight_bulge : 0.0};
  const double sum = w[0] + w[1] + w[2] + w[3];
  if (!(sum > 0)) return {};
  std::size_t n[4] = {};
  std::size_t total = 0;
  for (int k = 0; k < 4; ++k) {
    n[k] = static_cast<std::size_t>(std::llround(static_cast<double>(p.n_particles) * w[k] / sum));
    total += n[k];
  }
  // The rounding remainder (+-1 or 2) goes to the component with the largest weight.
  const int big = static_cast<int>(std::max_element(w, w + 4) - w);
  n[big] = n[big] + p.n_particles - total;
  return {n[0], n[1], n[2], n[3]};
}

void validate(const DiscGalaxyParams& p) {
  const bool ok = p.disc_mass >= 0 && p.disc_scale_length > 0 && p.disc_scale_height > 0 &&
                  p.gas_fraction >= 0 && p.gas_fraction <= 1 && p.gas_scale_length > 0 &&
                  p.gas_scale_height > 0 && p.gas_u > 0 && p.toomre_q > 0 && p.bulge_mass >= 0 &&
                  p.bulge_scale > 0 && p.halo_mass > 0 && p.halo_scale > 0 && p.virial_radius > 0 &&
                  p.concentration > 0 && p.n_particles > 0;
  if (!ok) throw InputError("disc galaxy: a mass, length, fraction or count is out of range");
  const ParticleSplit s = split_particles(p);
  const auto need = [](double mass, std::size_t n) { return !(mass > 0) || n > 0; };
  if (!need(p.stellar_disc_mass(), s.disc) || !need(p.gas_mass(), s.gas) ||
      !need(p.bulge_mass, s.bulge) || (p.halo == HaloKind::live && s.halo == 0))
    throw InputError("disc galaxy: too few particles for every component to get one");
}

}  // namespace orbita::galaxy
