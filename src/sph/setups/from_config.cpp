// [setup]: the type and the parameters of each setup, read from the scene.
#include <fmt/format.h>

#include <stdexcept>

#include "orbita/core/errors.hpp"
#include "orbita/core/particle_budget.hpp"
#include "orbita/sph/gravity_setups.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

LatticeType read_lattice(Section& s, const char* fallback) {
  return s.choice<LatticeType>("lattice", fallback,
                               {{"cubic", LatticeType::cubic},
                                {"close_packed", LatticeType::close_packed},
                                {"glass", LatticeType::glass}});
}

SetupType read_setup_type(Section& s) {
  return s.choice<SetupType>("type", "uniform",
                             {{"uniform", SetupType::uniform},
                              {"sod", SetupType::sod},
                              {"sedov", SetupType::sedov},
                              {"toy_star", SetupType::toy_star},
                              {"kelvin_helmholtz", SetupType::kelvin_helmholtz},
                              {"gresho", SetupType::gresho},
                              {"evrard", SetupType::evrard},
                              {"cloud", SetupType::cloud},
                              {"disc", SetupType::disc},
                              {"hernquist_sphere", SetupType::hernquist_sphere},
                              {"plummer_sphere", SetupType::plummer_sphere},
                              {"disc_galaxy", SetupType::disc_galaxy},
                              {"galaxy_merger", SetupType::galaxy_merger},
                              {"file", SetupType::file}});
}

bool is_gravity_setup(SetupType t) {
  return t != SetupType::uniform && t != SetupType::sod && t != SetupType::sedov &&
         t != SetupType::toy_star && t != SetupType::kelvin_helmholtz && t != SetupType::gresho;
}

namespace {

// Peak resident bytes per SPH particle of a run (measured at 2.1e6 particles with gravity: about
// 650-700 B): a count whose run cannot fit in this machine's memory is refused at the key.
constexpr double kPeakBytesPerParticle = 700.0;

double particle_count(Section& s, double fallback, double at_least = 1) {
  return static_cast<double>(orbita::particle_count(s, static_cast<std::int64_t>(fallback),
                                                    {at_least, kPeakBytesPerParticle}));
}

InitialConditions sod(Section& s, const SphOptions& o) {
  SodParams p;
  p.n_particles = particle_count(s, p.n_particles);
  p.rho_left = s.number("rho_left", p.rho_left, Bounds::positive());
  p.P_left = s.number("P_left", p.P_left, Bounds::positive());
  p.rho_right = s.number("rho_right", p.rho_right, Bounds::positive());
  p.P_right = s.number("P_right", p.P_right, Bounds::positive());
  p.dim = static_cast<int>(s.integer("dim", p.dim, Bounds::between(1, 3)));
  if (p.dim == 2) {
    s.report("dim", "must be 1 (line) or 3 (tube)");
    p.dim = 1;
  }
  if (p.dim == 3) {
    p.width = s.number("width", p.width, Bounds::positive());
    p.lattice = read_lattice(s, "close_packed");
  }
  return sod_setup(p, o);
}

InitialConditions sedov(Section& s, const SphOptions& o) {
  SedovParams p;
  p.n_particles = particle_count(s, p.n_particles);
  p.energy = s.number("energy", p.energy, Bounds::positive());
  p.rho = s.number("rho", p.rho, Bounds::positive());
  p.pressure = s.number("pressure", p.pressure, Bounds::positive());
  p.lattice = read_lattice(s, "cubic");
  return sedov_setup(p, o);
}

InitialConditions toy_star(Section& s, const SphOptions& o, const SetupContext& ctx) {
  ToyStarParams p;
  p.n_particles = particle_count(s, p.n_particles);
  p.radius = s.number("radius", p.radius, Bounds::positive());
  p.amplitude = s.number("amplitude", p.amplitude, Bounds::any());
  if (!ctx.harmonic_nu) s.report("type", "the toy_star setup needs [external] type = \"harmonic\"");
  p.nu = ctx.harmonic_nu.value_or(1.0);
  return toy_star_setup(p, o);
}

InitialConditions kelvin_helmholtz(Section& s, const SphOptions& o) {
  KelvinHelmholtzParams p;
  p.n_particles = particle_count(s, p.n_particles);
  p.amplitude = s.number("amplitude", p.amplitude, Bounds::any());
  p.pressure = s.number("pressure", p.pressure, Bounds::positive());
  p.smoothing = s.number("smoothing", p.smoothing, Bounds::non_negative());
  return kelvin_helmholtz_setup(p, o);
}

InitialConditions gresho(Section& s, const SphOptions& o) {
  GreshoParams p;
  p.n_particles = particle_count(s, p.n_particles);
  p.lattice = read_lattice(s, "close_packed");
  return gresho_setup(p, o);
}

InitialConditions uniform(Section& s, const SphOptions& o) {
  UniformParams p;
  p.dim = static_cast<int>(s.integer("dim", 3, Bounds::between(1, 3)));
  p.n_particles = particle_count(s, p.n_particles);
  p.rho = s.number("rho", p.rho, Bounds::positive());
  p.u = s.number("u", p.u, Bounds::positive());
  p.lattice = read_lattice(s, "close_packed");
  const Vec3 lo = s.vec3("box_lo", Vec3(-0.5, -0.5, -0.5));
  const Vec3 hi = s.vec3("box_hi", Vec3(0.5, 0.5, 0.5));
  for (int a = 0; a < 3; ++a) {
    p.box.lo[a] = a < p.dim ? lo[a] : 0.0;
    p.box.hi[a] = a < p.dim ? hi[a] : 0.0;
    p.box.periodic[a] = a < p.dim;
    if (a < p.dim && !(hi[a] > lo[a])) {
      s.report("box_hi", "must exceed box_lo on every axis");
      p.box.lo[a] = -0.5;
      p.box.hi[a] = 0.5;
    }
  }
  return uniform_setup(p, o);
}

InitialConditions evrard(Section& s, const SphOptions& o) {
  EvrardParams p;
  // Fewer particles than about one kernel's neighbours (~58 at eta 1.2) make no SPH sphere (the
  // glass cannot relax, the h iteration cannot converge): refused at the key.
  p.n_particles = particle_count(s, p.n_particles, 64);
  p.mass = s.number("mass", p.mass, Bounds::positive());
  p.radius = s.number("radius", p.radius, Bounds::positive());
  p.u0 = s.number("u0", p.u0, Bounds::positive());
  p.lattice = read_lattice(s, "glass");
  return evrard_setup(p, o);
}

InitialConditions cloud(Section& s, SphOptions& o) {
  CloudParams p;
  p.n_particles = particle_count(s, p.n_particles);
  p.mass = s.number("mass", p.mass, Bounds::positive());
  p.radius = s.number("radius", p.radius, Bounds::positive());
  p.alpha_thermal = s.number("alpha_thermal", p.alpha_thermal, Bounds::positive());
  p.beta_rotation = s.number("beta_rotation", p.beta_rotation, Bounds::non_negative());
  p.amplitude = s.number("amplitude", p.amplitude, Bounds::between(0.0, 0.9));
  if (o.eos.type != EosType::isothermal && o.eos.type != EosType::barotropic)
    s.report("type", "the cloud setup needs [eos] type = \"isothermal\" or \"barotropic\"");
  o.eos.cs = cloud_sound_speed(p);
  return cloud_setup(p, o);
}

InitialConditions disc(Section& s, SphOptions& o, const SetupContext& ctx) {
  DiscParams p;
  p.n_particles = particle_count(s, p.n_particles);
  p.disc_mass = s.number("disc_mass", p.disc_mass, Bounds::non_negative());
  p.r_in = s.number("r_in", p.r_in, Bounds::positive());
  p.r_out = s.number("r_out", p.r_out, Bounds::positive());
  if (!(p.r_out > p.r_in)) {
    s.report("r_out", fmt::format("must exceed r_in = {} (got {})", p.r_in, p.r_out));
    p.r_out = 2.0 * p.r_in;
  }
  p.p = s.number("p", p.p, Bounds::any());
  p.aspect_ratio = s.number("aspect_ratio", p.aspect_ratio, Bounds::positive());
  p.r0 = s.number("r0", p.r0, Bounds::positive());
  p.alpha_ss = s.number("alpha_ss", p.alpha_ss, Bounds::non_negative());
  p.seed = static_cast<std::uint64_t>(s.integer("seed", 1, Bounds::non_negative()));
  if (o.eos.type != EosType::locally_isothermal)
    s.report(
        "type",
        "the disc setup needs [eos] type = \"locally_isothermal\" (cs is set from aspect_ratio)");
  if (!ctx.star_mass)
    s.report("type", "the disc setup needs the star as the first [[bodies]] entry");
  return disc_setup(p, ctx.star_mass.value_or(1.0), o);
}

}  // namespace

InitialConditions make_initial_conditions(Section s, SphOptions& o, const SetupContext& ctx) {
  switch (read_setup_type(s)) {
    case SetupType::sod:
      return sod(s, o);
    case SetupType::sedov:
      return sedov(s, o);
    case SetupType::toy_star:
      return toy_star(s, o, ctx);
    case SetupType::kelvin_helmholtz:
      return kelvin_helmholtz(s, o);
    case SetupType::gresho:
      return gresho(s, o);
    case SetupType::evrard:
      return evrard(s, o);
    case SetupType::cloud:
      return cloud(s, o);
    case SetupType::disc:
      return disc(s, o, ctx);
    case SetupType::uniform:
      break;
    case SetupType::hernquist_sphere:
    case SetupType::plummer_sphere:
    case SetupType::disc_galaxy:
    case SetupType::galaxy_merger:
    case SetupType::file:
      // The caller (sim::make_gas_system) dispatches these to src/galaxy and src/sim/setups.
      throw std::logic_error("make_initial_conditions: setup type made outside orbita::sph");
  }
  return uniform(s, o);
}

}  // namespace orbita::sph
