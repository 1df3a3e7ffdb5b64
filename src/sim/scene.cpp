// Loading and validating a scene: every component reads its keys, then unknown keys are errors.
#include <fmt/format.h>

#include "orbita/core/errors.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/run.hpp"
#include "orbita/sim/run_options.hpp"
#include "setups/same_physics.hpp"

namespace orbita::sim {

std::unique_ptr<Model> make_model(Section root, ModelContext& ctx) {
  if (root.has("sph") || root.has("setup")) return make_gas_model(make_gas_system(root, &ctx));
  if (ctx.comm && ctx.comm->size() > 1)
    throw InputError(
        "N-body scenes (no [sph] or [setup]) run on one rank: start orbita without "
        "mpirun (they are fast there: see docs/nbody.md)");
  return make_nbody_model(root);
}

namespace {

// A file setup from an Orbita snapshot continues from its checkpoint when the physics is the
// original's (same_physics.hpp); otherwise it starts from the particles, and says why.
void continue_from_file(Scene& s, ModelContext& ctx) {
  if (!ctx.checkpoint) return;
  if (auto diff =
          physics_difference(s.config.resolved_flat(), ctx.origin_parameters, ctx.has_points)) {
    s.notes.push_back("the file's /Checkpoint is not used (the physics differs: " + *diff +
                      "); the run starts from its particles at t = 0");
    return;
  }
  s.model->restore(*ctx.checkpoint);
  s.notes.push_back(
      fmt::format("same physics as the file's run: continuing from its /Checkpoint at t = {:.6g}",
                  s.model->time()));
}

}  // namespace

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                 std::shared_ptr<const par::Comm> comm) {
  Scene s{file, file.stem().string(), Config::load(file), {}, {}, {}, nullptr, {}};
  if (comm) s.comm = comm;
  for (const auto& o : overrides) s.config.set(o);
  Section root = s.config.root();
  // Reading goes on past a problem, so that one run names them all; it stops only at a problem
  // it cannot pass (a ConfigError thrown), or at an error that the problems already found caused.
  bool complete = true;
  ModelContext ctx;
  ctx.scene_dir = file.parent_path();
  if (s.comm->size() > 1) ctx.comm = s.comm;
  try {
    root.string("title", s.name);
    root.string("description", "");
    s.units = UnitSystem::from_config(root.section("units"));
    if (root.has("units")) ctx.scene_units = s.units;
    s.run = read_run(root);
    s.output = read_output(root, s.name, s.run.t_end);
    s.model = make_model(root, ctx);
    // A file setup without [units]: the run's units are the file's (G = 1).
    if (ctx.run_units) s.units = *ctx.run_units;
  } catch (const ConfigError& e) {
    s.config.add_problem(e);
    complete = false;
  } catch (const std::exception&) {
    if (!s.config.has_problems()) throw;
    complete = false;
  }
  s.config.finish(complete);
  if (!s.model) throw RunError("internal error: a scene without problems built no model");
  s.notes.insert(s.notes.begin(), ctx.messages.begin(), ctx.messages.end());
  continue_from_file(s, ctx);
  return s;
}

}  // namespace orbita::sim
