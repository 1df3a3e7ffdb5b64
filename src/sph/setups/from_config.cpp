#include "orbita/sph/setups.hpp"

namespace orbita::sph {

LatticeType read_lattice(Section& s, const char* fallback) {
  return s.choice<LatticeType>("lattice", fallback,
                               {{"cubic", LatticeType::cubic},
                                {"close_packed", LatticeType::close_packed},
                                {"glass", LatticeType::glass}});
}

namespace {
enum class SetupType { uniform, sod, sedov, toy_star, kelvin_helmholtz, gresho };
}  // namespace

InitialConditions make_initial_conditions(Section s, const SphOptions& o) {
  const SetupType type = s.choice<SetupType>("type", "uniform",
                                             {{"uniform", SetupType::uniform},
                                              {"sod", SetupType::sod},
                                              {"sedov", SetupType::sedov},
                                              {"toy_star", SetupType::toy_star},
                                              {"kelvin_helmholtz", SetupType::kelvin_helmholtz},
                                              {"gresho", SetupType::gresho}});
  const Bounds count{1.0, 1e9, false, false};
  switch (type) {
    case SetupType::sod: {
      SodParams p;
      p.n = static_cast<double>(s.integer("n_particles", static_cast<std::int64_t>(p.n), count));
      p.rho_l = s.number("rho_left", p.rho_l, Bounds::positive());
      p.P_l = s.number("P_left", p.P_l, Bounds::positive());
      p.rho_r = s.number("rho_right", p.rho_r, Bounds::positive());
      p.P_r = s.number("P_right", p.P_r, Bounds::positive());
      p.dim = static_cast<int>(s.integer("dim", p.dim, Bounds::between(1, 3)));
      if (p.dim == 2) s.fail("dim", "must be 1 (line) or 3 (tube)");
      if (p.dim == 3) {
        p.width = s.number("width", p.width, Bounds::positive());
        p.lattice = read_lattice(s, "close_packed");
      }
      return sod_setup(p, o);
    }
    case SetupType::sedov: {
      SedovParams p;
      p.n = static_cast<double>(s.integer("n_particles", static_cast<std::int64_t>(p.n), count));
      p.energy = s.number("energy", p.energy, Bounds::positive());
      p.rho = s.number("rho", p.rho, Bounds::positive());
      p.pressure = s.number("pressure", p.pressure, Bounds::positive());
      p.lattice = read_lattice(s, "cubic");
      return sedov_setup(p, o);
    }
    case SetupType::toy_star: {
      ToyStarParams p;
      p.n = static_cast<double>(s.integer("n_particles", static_cast<std::int64_t>(p.n), count));
      p.radius = s.number("radius", p.radius, Bounds::positive());
      p.amplitude = s.number("amplitude", p.amplitude, Bounds::any());
      return toy_star_setup(p, o);
    }
    case SetupType::kelvin_helmholtz: {
      KelvinHelmholtzParams p;
      p.n = static_cast<double>(s.integer("n_particles", static_cast<std::int64_t>(p.n), count));
      p.amplitude = s.number("amplitude", p.amplitude, Bounds::any());
      p.pressure = s.number("pressure", p.pressure, Bounds::positive());
      p.smoothing = s.number("smoothing", p.smoothing, Bounds::non_negative());
      return kelvin_helmholtz_setup(p, o);
    }
    case SetupType::gresho: {
      GreshoParams p;
      p.n = static_cast<double>(s.integer("n_particles", static_cast<std::int64_t>(p.n), count));
      p.lattice = read_lattice(s, "close_packed");
      return gresho_setup(p, o);
    }
    case SetupType::uniform:
      break;
  }
  UniformParams p;
  p.dim = static_cast<int>(s.integer("dim", 3, Bounds::between(1, 3)));
  p.n = static_cast<double>(s.integer("n_particles", static_cast<std::int64_t>(p.n), count));
  p.rho = s.number("rho", p.rho, Bounds::positive());
  p.u = s.number("u", p.u, Bounds::positive());
  p.lattice = read_lattice(s, "close_packed");
  const Vec3 lo = s.vec3("box_lo", Vec3(-0.5, -0.5, -0.5));
  const Vec3 hi = s.vec3("box_hi", Vec3(0.5, 0.5, 0.5));
  for (int a = 0; a < 3; ++a) {
    p.box.lo[a] = a < p.dim ? lo[a] : 0.0;
    p.box.hi[a] = a < p.dim ? hi[a] : 0.0;
    p.box.periodic[a] = a < p.dim;
    if (a < p.dim && !(hi[a] > lo[a])) s.fail("box_hi", "must exceed box_lo on every axis");
  }
  return uniform_setup(p, o);
}

}  // namespace orbita::sph
