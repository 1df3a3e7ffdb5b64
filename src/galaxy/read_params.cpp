// [setup] keys of the galaxy setups, galactic units (kpc, 1e10 Msun, 207.4 km/s; G = 1).
//
// hernquist_sphere, plummer_sphere:
//   n_particles 10000, mass 1, scale 1, truncation (in scales) 100 (Hernquist) | 20 (Plummer),
//   softening 0.01, seed 1
// disc_galaxy (and both galaxies of galaxy_merger):
//   n_particles 100000 (merger: 200000, both galaxies), seed 1
//   disc_mass 5 (stars + gas), disc_scale_length 3, disc_scale_height 0.3 (z0 of sech^2(z/z0)),
//   gas_fraction 0.1, gas_scale_length = disc_scale_length, gas_scale_height = disc_scale_height,
//   gas_u 0.005, toomre_q 1.5, bulge_mass 1 (0: none), bulge_scale 0.6, bulge_truncation 40
//   (scales), halo "live" | "static", halo_profile "hernquist" | "nfw", halo_mass 100 (NFW: the
//   virial mass), halo_scale 30 (Hernquist), virial_radius 200 and concentration 10 (NFW),
//   halo_truncation_radius 10 halo_scale (Hernquist) | virial_radius (NFW),
//   particle_weight_halo 0.6, particle_weight_disc 0.25, particle_weight_gas 0.1,
//   particle_weight_bulge 0.05, softening_dark_matter 0.2, softening_stars 0.05
// galaxy_merger, besides: mass_ratio 1, pericentre 10, separation 100, inclination_1 0,
//   omega_1 0, inclination_2 0, omega_2 0 (degrees)
#include "read_params.hpp"

#include <numbers>

#include "orbita/core/particle_budget.hpp"

namespace orbita::galaxy {

namespace {

// Peak resident bytes per collisionless particle of a run (set-up plus tree: the Hernquist sphere
// grows by 440 B per particle from 1e5 to 5e5): a count whose run cannot fit in this machine's
// memory is refused at the key.
constexpr double kPeakBytesPerParticle = 500.0;

std::size_t count(Section& s, std::int64_t fallback) {
  return static_cast<std::size_t>(particle_count(s, fallback, {1, kPeakBytesPerParticle}));
}

std::uint64_t seed(Section& s) {
  return static_cast<std::uint64_t>(s.integer("seed", 1, Bounds::non_negative()));
}

double degrees(Section& s, const char* key) {
  return s.number(key, 0.0, Bounds::between(-360, 360)) * std::numbers::pi / 180;
}

void read_halo(Section& s, DiscGalaxyParams& p) {
  p.halo = s.choice<HaloKind>("halo", "live",
                              {{"live", HaloKind::live}, {"static", HaloKind::static_potential}});
  p.halo_profile =
      s.choice<HaloProfile>("halo_profile", "hernquist",
                            {{"hernquist", HaloProfile::hernquist}, {"nfw", HaloProfile::nfw}});
  p.halo_mass = s.number("halo_mass", p.halo_mass, Bounds::positive());
  if (p.halo_profile == HaloProfile::hernquist) {
    p.halo_scale = s.number("halo_scale", p.halo_scale, Bounds::positive());
  } else {
    p.virial_radius = s.number("virial_radius", p.virial_radius, Bounds::positive());
    p.concentration = s.number("concentration", p.concentration, Bounds{1.0, 100.0});
  }
  if (p.halo == HaloKind::live) {
    p.halo_truncation_radius =
        s.number("halo_truncation_radius", p.halo_truncation(), Bounds::positive());
    p.weight_halo = s.number("particle_weight_halo", p.weight_halo, Bounds::non_negative());
    p.softening_dark_matter =
        s.number("softening_dark_matter", p.softening_dark_matter, Bounds::positive());
  }
}

}  // namespace

SphereParams read_sphere(Section& s, SphereProfile profile) {
  SphereParams p;
  p.profile = profile;
  p.n_particles = count(s, 10000);
  p.mass = s.number("mass", p.mass, Bounds::positive());
  p.scale = s.number("scale", p.scale, Bounds::positive());
  p.truncation =
      s.number("truncation", profile == SphereProfile::hernquist ? 100.0 : 20.0, Bounds{1.0, 1e4});
  p.softening = s.number("softening", p.softening, Bounds::positive());
  p.seed = seed(s);
  return p;
}

DiscGalaxyParams read_disc_galaxy(Section& s, std::size_t default_particles) {
  DiscGalaxyParams p;
  p.n_particles = count(s, static_cast<std::int64_t>(default_particles));
  p.seed = seed(s);
  p.disc_mass = s.number("disc_mass", p.disc_mass, Bounds::non_negative());
  p.disc_scale_length = s.number("disc_scale_length", p.disc_scale_length, Bounds::positive());
  p.disc_scale_height = s.number("disc_scale_height", p.disc_scale_height, Bounds::positive());
  p.gas_fraction = s.number("gas_fraction", p.gas_fraction, Bounds::between(0, 1));
  if (p.gas_mass() > 0) {
    p.gas_scale_length = s.number("gas_scale_length", p.disc_scale_length, Bounds::positive());
    p.gas_scale_height = s.number("gas_scale_height", p.disc_scale_height, Bounds::positive());
    p.gas_u = s.number("gas_u", p.gas_u, Bounds::positive());
    p.weight_gas = s.number("particle_weight_gas", p.weight_gas, Bounds::non_negative());
  } else {
    p.gas_scale_length = p.disc_scale_length, p.gas_scale_height = p.disc_scale_height;
  }
  p.toomre_q = s.number("toomre_q", p.toomre_q, Bounds{0.1, 100.0});
  p.bulge_mass = s.number("bulge_mass", p.bulge_mass, Bounds::non_negative());
  if (p.bulge_mass > 0) {
    p.bulge_scale = s.number("bulge_scale", p.bulge_scale, Bounds::positive());
    p.bulge_truncation = s.number("bulge_truncation", p.bulge_truncation, Bounds{1.0, 1e4});
    p.weight_bulge = s.number("particle_weight_bulge", p.weight_bulge, Bounds::non_negative());
  }
  read_halo(s, p);
  p.weight_disc = s.number("particle_weight_disc", p.weight_disc, Bounds::non_negative());
  p.softening_stars = s.number("softening_stars", p.softening_stars, Bounds::positive());
  // Every component present needs a particle: reported, then made with the default weights (and
  // count, if still too few) so that reading can go on.
  const auto missing = [](const DiscGalaxyParams& q) {
    const ParticleSplit n = split_particles(q);
    return (q.stellar_disc_mass() > 0 && n.disc == 0) || (q.gas_mass() > 0 && n.gas == 0) ||
           (q.bulge_mass > 0 && n.bulge == 0) || (q.halo == HaloKind::live && n.halo == 0);
  };
  if (missing(p)) {
    s.report("n_particles",
             "too few particles (or a zero particle_weight_*) for every component to get one");
    const DiscGalaxyParams d;
    p.weight_halo = d.weight_halo, p.weight_disc = d.weight_disc, p.weight_gas = d.weight_gas,
    p.weight_bulge = d.weight_bulge;
    if (missing(p)) p.n_particles = d.n_particles;
  }
  return p;
}

MergerParams read_merger(Section& s) {
  MergerParams p;
  p.galaxy = read_disc_galaxy(s, 200000);
  if (p.galaxy.halo != HaloKind::live) {
    s.report("halo", "a merger needs live halos (a static halo cannot follow its galaxy)");
    p.galaxy.halo = HaloKind::live;
  }
  p.mass_ratio = s.number("mass_ratio", p.mass_ratio, Bounds{1e-3, 1e3, false, false});
  p.pericentre = s.number("pericentre", p.pericentre, Bounds::positive());
  p.separation = s.number("separation", p.separation, Bounds::positive());
  if (p.separation < p.pericentre) {
    s.report("separation", "must be at least the pericentre");
    p.separation = p.pericentre;
  }
  p.inclination_1 = degrees(s, "inclination_1");
  p.omega_1 = degrees(s, "omega_1");
  p.inclination_2 = degrees(s, "inclination_2");
  p.omega_2 = degrees(s, "omega_2");
  return p;
}

}  // namespace orbita::galaxy
