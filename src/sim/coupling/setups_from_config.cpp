// [setup] reading for the self-gravitating scenes.
#include "orbita/core/errors.hpp"
#include "orbita/sim/coupling/setups.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sim::coupling {

namespace {
enum class GravitySetup { other, evrard, cloud, disc };

GravitySetup setup_type(Section& s) {
  const std::string t = s.string("type", "uniform");
  if (t == "evrard") return GravitySetup::evrard;
  if (t == "cloud") return GravitySetup::cloud;
  if (t == "disc") return GravitySetup::disc;
  return GravitySetup::other;
}

double count(Section& s, double fallback, double at_least = 1) {
  return static_cast<double>(s.integer("n_particles", static_cast<std::int64_t>(fallback),
                                       Bounds{at_least, 1e9, false, false}));
}
}  // namespace

bool is_gravity_setup(Section s) {
  return setup_type(s) != GravitySetup::other;
}

sph::InitialConditions make_gravity_setup(Section s, const PointMasses& bodies,
                                          sph::SphOptions& o) {
  switch (setup_type(s)) {
    case GravitySetup::evrard: {
      EvrardParams p;
      // Fewer particles than about one kernel's neighbours (~58 at eta 1.2) make no SPH sphere
      // (the glass cannot relax, the h iteration cannot converge): refused at the key.
      p.n = count(s, p.n, 64);
      p.mass = s.number("mass", p.mass, Bounds::positive());
      p.radius = s.number("radius", p.radius, Bounds::positive());
      p.u0 = s.number("u0", p.u0, Bounds::positive());
      p.lattice = sph::read_lattice(s, "glass");
      return evrard_setup(p, o);
    }
    case GravitySetup::cloud: {
      CloudParams p;
      p.n = count(s, p.n);
      p.mass = s.number("mass", p.mass, Bounds::positive());
      p.radius = s.number("radius", p.radius, Bounds::positive());
      p.alpha = s.number("alpha_thermal", p.alpha, Bounds::positive());
      p.beta = s.number("beta_rotation", p.beta, Bounds::non_negative());
      p.amplitude = s.number("amplitude", p.amplitude, Bounds::between(0.0, 0.9));
      if (o.eos.type != sph::EosType::isothermal && o.eos.type != sph::EosType::barotropic)
        s.fail("type", "the cloud setup needs [eos] type = \"isothermal\" or \"barotropic\"");
      o.eos.cs = cloud_sound_speed(p);
      return cloud_setup(p, o);
    }
    case GravitySetup::disc: {
      DiscParams p;
      p.n = count(s, p.n);
      p.disc_mass = s.number("disc_mass", p.disc_mass, Bounds::non_negative());
      p.r_in = s.number("r_in", p.r_in, Bounds::positive());
      p.r_out = s.number("r_out", p.r_out, Bounds::positive());
      p.p = s.number("p", p.p, Bounds::any());
      p.aspect_ratio = s.number("aspect_ratio", p.aspect_ratio, Bounds::positive());
      p.r0 = s.number("r0", p.r0, Bounds::positive());
      p.alpha_ss = s.number("alpha_ss", p.alpha_ss, Bounds::non_negative());
      p.seed = static_cast<std::uint64_t>(s.integer("seed", 1, Bounds::non_negative()));
      if (o.eos.type != sph::EosType::locally_isothermal)
        s.fail("type",
               "the disc setup needs [eos] type = \"locally_isothermal\" (cs is set from "
               "aspect_ratio)");
      if (bodies.size() == 0)
        s.fail("type", "the disc setup needs the star as the first [[bodies]] entry");
      return disc_setup(p, bodies.mass[0], o);
    }
    case GravitySetup::other:
      break;
  }
  throw InputError("make_gravity_setup: not a gravity setup");
}

}  // namespace orbita::sim::coupling
