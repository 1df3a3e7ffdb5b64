// A gas scene read into its physics (gas_physics.hpp), its initial conditions and its driver.
// The tables are read in a fixed order (which is also the order of the resolved scene written
// into every output): [setup] type first unless the scene has [gravity], [sinks] or bodies, then
// [sph], [eos], [integrator], [external], then [gravity], [nbody], [[bodies]], [sinks] when the
// scene has self-gravity, bodies or sinks (or a self-gravitating setup), then [setup].
#include <memory>

#include "orbita/core/errors.hpp"
#include "orbita/nbody/options.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sim {

namespace {

gravity::ExternalPotential read_external(Section root) {
  gravity::ExternalPotential p;
  Section x = root.section("external");
  p.type = x.choice<gravity::ExternalType>("type", "none",
                                           {{"none", gravity::ExternalType::none},
                                            {"point_mass", gravity::ExternalType::point_mass},
                                            {"harmonic", gravity::ExternalType::harmonic}});
  if (p.type == gravity::ExternalType::point_mass) {
    p.mass = x.number("mass", 1.0, Bounds::positive());
    p.softening = x.number("softening", 0.0, Bounds::non_negative());
  }
  if (p.type == gravity::ExternalType::harmonic) p.nu = x.number("nu", 1.0, Bounds::positive());
  return p;
}

GravityOptions read_gravity(Section root, const sph::SphOptions& o) {
  GravityOptions g;
  Section s = root.section("gravity");
  g.self_gravity = s.boolean("enabled", root.has("gravity"));
  g.method = s.choice<GravityMethod>(
      "method", "tree", {{"tree", GravityMethod::tree}, {"direct", GravityMethod::direct}});
  g.tree = gravity::read_tree_options(s);
  g.tree.G = 1.0;
  g.tree.kernel = o.kernel;
  g.tree.validate();
  g.point_softening = s.number("point_softening", 0.0, Bounds::non_negative());
  return g;
}

// How the bodies move, and their accretion radii: the star's (body 0) and every other body's.
BodyOptions read_body_options(Section root, bool has_bodies) {
  BodyOptions b;
  Section gs = root.section("gravity");
  b.gas_on_bodies = gs.boolean("gas_on_points", true);
  b.motion = gs.choice<BodyMotion>(
      "bodies", has_bodies ? "wisdom_holman" : "leapfrog",
      {{"wisdom_holman", BodyMotion::wisdom_holman}, {"leapfrog", BodyMotion::leapfrog}});
  if (!has_bodies) return b;
  b.nbody = nbody::parse_options(root.section("nbody"));
  return b;
}

void read_accretion_radii(Section root, BodyOptions& b, std::size_t n_bodies) {
  Section gs = root.section("gravity");
  const double rs = gs.number("star_accretion_radius", 0.0, Bounds::non_negative());
  const double rp = gs.number("planet_accretion_radius", 0.0, Bounds::non_negative());
  b.accretion_radius.assign(n_bodies, rp);
  if (!b.accretion_radius.empty()) b.accretion_radius[0] = rs;
}

std::optional<SinkParams> read_sinks(Section root, const BodyOptions& b, std::size_t n_bodies) {
  Section sk = root.section("sinks");
  const bool enabled = sk.boolean("enabled", root.has("sinks"));
  SinkParams p;
  p.rho_threshold = sk.number("rho_threshold", p.rho_threshold, Bounds::positive());
  p.radius = sk.number("radius", p.radius, Bounds::positive());
  if (enabled && b.motion == BodyMotion::wisdom_holman && n_bodies > 0)
    sk.fail("enabled", "sink creation needs [gravity] bodies = \"leapfrog\"");
  if (!enabled) return std::nullopt;
  return p;
}

}  // namespace

std::unique_ptr<GasSystem> make_gas_system(Section root) {
  const bool has_bodies = root.has("bodies");
  const bool gravity_tables = root.has("gravity") || root.has("sinks") || has_bodies;
  Section setup = root.section("setup");
  std::optional<sph::SetupType> type;
  if (!gravity_tables && root.has("setup")) type = sph::read_setup_type(setup);
  GasPhysics physics;
  physics.sph = sph::read_options(root, 3);
  physics.external = read_external(root);
  PointMasses bodies;
  if (gravity_tables || (type && sph::is_gravity_setup(*type))) {
    physics.gravity = read_gravity(root, physics.sph);
    BodyOptions b = read_body_options(root, has_bodies);
    if (has_bodies) {
      bodies = nbody::read_bodies(root, b.nbody);
      read_accretion_radii(root, b, bodies.size());
    }
    physics.sinks = read_sinks(root, b, bodies.size());
    if (has_bodies) physics.bodies = std::move(b);
  }
  sph::SetupContext ctx;
  if (bodies.size() > 0) ctx.star_mass = bodies.mass[0];
  if (physics.external.type == gravity::ExternalType::harmonic)
    ctx.harmonic_nu = physics.external.nu;
  sph::InitialConditions ic = sph::make_initial_conditions(setup, physics.sph, ctx);
  return std::make_unique<GasSystem>(physics, std::move(ic), std::move(bodies));
}

}  // namespace orbita::sim
