// CoupledModel: the sim::Model face of CoupledSystem.
#include "orbita/sim/coupling/coupled_model.hpp"

#include <algorithm>

#include "orbita/nbody/options.hpp"
#include "orbita/sim/coupling/coupled_system.hpp"
#include "orbita/sim/coupling/setups.hpp"

namespace orbita::sim::coupling {

namespace {

class CoupledModel final : public Model {
 public:
  explicit CoupledModel(std::unique_ptr<CoupledSystem> sys) : sys_ptr_(std::move(sys)) {}

  double time() const override { return sys_.time(); }
  double dt() const override { return sys_.next_dt(); }
  void step(double t_max) override { sys_.step(t_max); }

  GasParticles gas() const override { return sys_.gas().output_fields(); }
  PointMasses bodies() const override { return sys_.points(); }
  // Self-gravity and point masses need open 3D boxes (CoupledSystem checks): the bounds written
  // are the gas's current extent, for reference.
  Domain domain() const override {
    Domain d;
    const sph::GasState& g = sys_.gas();
    if (g.size() == 0) return d;
    d.lo = d.hi = {g.x[0], g.y[0], g.z[0]};
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double p[3] = {g.x[i], g.y[i], g.z[i]};
      for (int a = 0; a < 3; ++a)
        d.lo[a] = std::min(d.lo[a], p[a]), d.hi[a] = std::max(d.hi[a], p[a]);
    }
    return d;
  }

  Diagnostics diagnostics() const override {
    const Energies e = sys_.energies();
    Diagnostics d;
    d.time = sys_.time();
    d.dt = sys_.next_dt();
    d.energy_kinetic = e.kinetic;
    d.energy_thermal = e.thermal;
    d.energy_potential = e.potential;
    d.momentum = e.momentum;
    d.angular_momentum = e.angular_momentum;
    return d;
  }
  std::vector<std::string> take_messages() override { return sys_.take_messages(); }
  const PhaseTimers& timers() const override { return sys_.timers(); }
  State save() const override { return sys_.save(); }
  void restore(const State& s) override { sys_.restore(s); }

 private:
  std::unique_ptr<CoupledSystem> sys_ptr_;
  CoupledSystem& sys_ = *sys_ptr_;
};

}  // namespace

bool wants_coupled_model(Section root) {
  if (root.has("gravity") || root.has("sinks")) return true;
  if ((root.has("sph") || root.has("setup")) && root.has("bodies")) return true;
  return root.has("setup") && is_gravity_setup(root.section("setup"));
}

std::unique_ptr<Model> make_coupled_model(Section root, const UnitSystem& /*units*/) {
  return std::make_unique<CoupledModel>(make_coupled_system(root));
}

std::unique_ptr<CoupledSystem> make_coupled_system(Section root) {
  sph::SphOptions o = sph::read_options(root, 3);
  CouplingConfig c;
  c.gravity = read_gravity_config(root, o);
  Section gs = root.section("gravity");
  c.gas_on_points = gs.boolean("gas_on_points", true);
  // How point masses move: [[bodies]] default to Wisdom-Holman; sinks always move by leapfrog.
  c.mode = gs.choice<PointMode>(
      "bodies", root.has("bodies") ? "wisdom_holman" : "leapfrog",
      {{"wisdom_holman", PointMode::wisdom_holman}, {"leapfrog", PointMode::leapfrog}});
  PointMasses bodies;
  if (root.has("bodies")) {
    c.nbody = nbody::parse_options(root.section("nbody"));
    bodies = nbody::read_bodies(root, c.nbody);
    // Accretion radii: the star's (body 0) and every other body's, absolute lengths.
    const double rs = gs.number("star_accretion_radius", 0.0, Bounds::non_negative());
    const double rp = gs.number("planet_accretion_radius", 0.0, Bounds::non_negative());
    c.accretion_radius.assign(bodies.size(), rp);
    if (!c.accretion_radius.empty()) c.accretion_radius[0] = rs;
  }
  Section sk = root.section("sinks");
  c.sinks = sk.boolean("enabled", root.has("sinks"));
  c.sink.rho_threshold = sk.number("rho_threshold", c.sink.rho_threshold, Bounds::positive());
  c.sink.radius = sk.number("radius", c.sink.radius, Bounds::positive());
  if (c.sinks && c.mode == PointMode::wisdom_holman && bodies.size() > 0)
    sk.fail("enabled", "sink creation needs [gravity] bodies = \"leapfrog\"");
  Section setup = root.section("setup");
  sph::InitialConditions ic = is_gravity_setup(setup) ? make_gravity_setup(setup, bodies, o)
                                                      : sph::make_initial_conditions(setup, o);
  return std::make_unique<CoupledSystem>(o, std::move(ic), std::move(c), std::move(bodies));
}

}  // namespace orbita::sim::coupling
