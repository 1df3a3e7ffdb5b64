// A gas scene read into its physics (gas_physics.hpp), its initial conditions and its driver.
// The tables are read in a fixed order (which is also the order of the resolved scene written
// into every output): [setup] type first unless the scene has [gravity], [sinks] or bodies, then
// [sph], [eos], [integrator], [external], then [gravity], [nbody], [[bodies]], [sinks] when the
// scene has self-gravity, bodies or sinks (or a self-gravitating setup), then [setup].
#include <fmt/format.h>

#include <memory>

#include "orbita/core/errors.hpp"
#include "orbita/galaxy/setup.hpp"
#include "orbita/nbody/options.hpp"
#include "orbita/sim/external_config.hpp"
#include "orbita/sim/gas_physics.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"
#include "orbita/sph/setups.hpp"
#include "setups/file_setup.hpp"

namespace orbita::sim {

namespace {

// Galaxies and files: self-gravity on unless the scene turns it off.
bool is_galaxy(sph::SetupType t) {
  using T = sph::SetupType;
  return t == T::hernquist_sphere || t == T::plummer_sphere || t == T::disc_galaxy ||
         t == T::galaxy_merger;
}

bool self_gravity_by_default(std::optional<sph::SetupType> t) {
  return t && (is_galaxy(*t) || *t == sph::SetupType::file);
}

// The particles of [setup]: the galaxies' (their static components become external
// potentials) or orbita::sph's.
sph::InitialConditions make_setup(Section setup, GasPhysics& physics,
                                  const sph::SetupContext& ctx) {
  const sph::SetupType type = sph::read_setup_type(setup);
  if (!is_galaxy(type)) return sph::make_initial_conditions(setup, physics.sph, ctx);
  galaxy::GalaxySetup g = galaxy::make_galaxy_setup(type, setup, physics.sph);
  for (auto& m : g.static_potential) physics.external.parts.push_back(std::move(m));
  return std::move(g.ic);
}

GravityOptions read_gravity(Section root, const sph::SphOptions& o, bool has_bodies,
                            bool by_default) {
  GravityOptions g;
  Section s = root.section("gravity");
  g.enabled = s.boolean("enabled", root.has("gravity") || by_default);
  // Collisionless particles' steps: resolved (and written into outputs) where they can occur.
  if (by_default || s.has("step_accuracy"))
    g.step_accuracy = s.number("step_accuracy", g.step_accuracy, Bounds::positive());
  g.method = s.choice<GravityMethod>(
      "method", "tree", {{"tree", GravityMethod::tree}, {"direct", GravityMethod::direct}});
  g.tree = gravity::read_tree_options(s);
  g.across_ranks = s.choice<RankTree>(
      "across_ranks", "replicated",
      {{"replicated", RankTree::replicated}, {"essential", RankTree::essential}});
  g.tree.G = 1.0;
  g.tree.kernel = o.kernel;
  g.tree.validate();
  g.point_softening = s.number("point_softening", 0.0, Bounds::non_negative());
  g.gas_on_points = s.boolean("gas_on_points", true);
  g.bodies = s.choice<BodyMotion>(
      "bodies", has_bodies ? "wisdom_holman" : "leapfrog",
      {{"wisdom_holman", BodyMotion::wisdom_holman}, {"leapfrog", BodyMotion::leapfrog}});
  return g;
}

void read_accretion_radii(Section root, GravityOptions& g) {
  Section s = root.section("gravity");
  g.star_accretion_radius = s.number("star_accretion_radius", 0.0, Bounds::non_negative());
  g.planet_accretion_radius = s.number("planet_accretion_radius", 0.0, Bounds::non_negative());
}

std::optional<SinkParams> read_sinks(Section root, const GravityOptions& g, std::size_t n_bodies) {
  Section sk = root.section("sinks");
  const bool enabled = sk.boolean("enabled", root.has("sinks"));
  SinkParams p;
  p.rho_threshold = sk.number("rho_threshold", p.rho_threshold, Bounds::positive());
  p.radius = sk.number("radius", p.radius, Bounds::positive());
  if (enabled && g.bodies == BodyMotion::wisdom_holman && n_bodies > 0) {
    sk.report("enabled", "sink creation needs [gravity] bodies = \"leapfrog\"");
    return std::nullopt;
  }
  if (!enabled) return std::nullopt;
  return p;
}

ParallelOptions read_parallel(Section root) {
  Section s = root.section("parallel");
  ParallelOptions p;
  p.balance = s.choice<Balance>("balance", "work",
                                {{"work", Balance::work}, {"measured", Balance::measured}});
  p.rebalance_threshold =
      s.number("rebalance_threshold", p.rebalance_threshold, Bounds::positive());
  return p;
}

// [setup] type = "file" (setups/file_setup.hpp): particles, bodies and units from a file; the
// run's units, the checkpoint and the original's parameters go back to the scene through `mc`.
std::unique_ptr<GasSystem> make_file_system(Section root, Section setup, GasPhysics& physics,
                                            bool has_bodies, PointMasses bodies,
                                            ModelContext* model_ctx) {
  ModelContext none;
  ModelContext& mc = model_ctx ? *model_ctx : none;
  if (!mc.scene_units && root.has("units"))
    mc.scene_units = UnitSystem::from_config(root.section("units"));
  FileSetup fs = read_file_setup(setup, physics.sph, mc.scene_dir, mc.scene_units);
  if (has_bodies && fs.bodies.size() > 0)
    setup.fail("path", "the file has point masses (/PartType5): remove the scene's [[bodies]]");
  if (fs.bodies.size() > 0 && fs.ic.dark_matter.size() + fs.ic.stars.size() > 0)
    setup.fail("path", fmt::format("{} has point masses (/PartType5) with {} dark matter and {} "
                                   "star particles: point masses with collisionless particles "
                                   "are not supported yet",
                                   fs.path.string(), fs.ic.dark_matter.size(), fs.ic.stars.size()));
  if (fs.ic.box.any_periodic() && physics.gravity && physics.gravity->enabled &&
      !root.section("gravity").has("enabled"))
    setup.fail("path", fs.path.string() +
                           " has a periodic box, and file setups turn "
                           "self-gravity on by default: set [gravity] enabled = false");
  if (fs.bodies.size() > 0) bodies = std::move(fs.bodies);
  mc.run_units = fs.run_units;
  mc.checkpoint = std::move(fs.checkpoint);
  mc.origin_parameters = std::move(fs.origin_parameters);
  mc.has_points = bodies.size() > 0;
  mc.messages = std::move(fs.messages);
  return std::make_unique<GasSystem>(physics, std::move(fs.ic), std::move(bodies),
                                     std::vector<std::unique_ptr<Operator>>{}, mc.comm);
}

}  // namespace

std::unique_ptr<GasSystem> make_gas_system(Section root, ModelContext* model_ctx) {
  const bool has_bodies = root.has("bodies");
  const bool gravity_tables = root.has("gravity") || root.has("sinks") || has_bodies;
  Section setup = root.section("setup");
  std::optional<sph::SetupType> type;
  if (!gravity_tables && root.has("setup")) type = sph::read_setup_type(setup);
  GasPhysics physics;
  physics.sph = sph::read_options(root, 3);
  physics.external = read_external(root);
  physics.parallel = read_parallel(root);
  PointMasses bodies;
  if (gravity_tables || (type && sph::is_gravity_setup(*type))) {
    GravityOptions g = read_gravity(root, physics.sph, has_bodies, self_gravity_by_default(type));
    if (has_bodies) {
      physics.nbody = nbody::parse_options(root.section("nbody"));
      bodies = nbody::read_bodies(root, *physics.nbody);
      read_accretion_radii(root, g);
    }
    physics.sinks = read_sinks(root, g, bodies.size());
    physics.gravity = g;
  }
  sph::SetupContext ctx;
  if (bodies.size() > 0) ctx.star_mass = bodies.mass[0];
  for (const auto& part : physics.external.parts)
    if (const auto* h = std::get_if<gravity::HarmonicModel>(&part)) ctx.harmonic_nu = h->nu;
  if (!type && root.has("setup")) type = sph::read_setup_type(setup);  // what make_i_c reads first
  if (type == sph::SetupType::file)
    return make_file_system(root, setup, physics, has_bodies, std::move(bodies), model_ctx);
  sph::InitialConditions ic = make_setup(setup, physics, ctx);
  return std::make_unique<GasSystem>(physics, std::move(ic), std::move(bodies),
                                     std::vector<std::unique_ptr<Operator>>{},
                                     model_ctx ? model_ctx->comm : nullptr);
}

}  // namespace orbita::sim
