// Loading and validating a scene: every component reads its keys, then unknown keys are errors.
#include "orbita/core/errors.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/run.hpp"
#include "orbita/sim/run_options.hpp"

namespace orbita::sim {

std::unique_ptr<Model> make_model(Section root, const UnitSystem& /*units*/) {
  if (root.has("sph") || root.has("setup")) return make_gas_model(make_gas_system(root));
  return make_nbody_model(root);
}

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Scene s{file, file.stem().string(), Config::load(file), {}, {}, {}, nullptr};
  for (const auto& o : overrides) s.config.set(o);
  Section root = s.config.root();
  // Reading goes on past a problem, so that one run names them all; it stops only at a problem
  // it cannot pass (a ConfigError thrown), or at an error that the problems already found caused.
  bool complete = true;
  try {
    root.string("title", s.name);
    root.string("description", "");
    s.units = UnitSystem::from_config(root.section("units"));
    s.run = read_run(root);
    s.output = read_output(root, s.name, s.run.t_end);
    s.model = make_model(root, s.units);
  } catch (const ConfigError& e) {
    s.config.add_problem(e);
    complete = false;
  } catch (const std::exception&) {
    if (!s.config.has_problems()) throw;
    complete = false;
  }
  s.config.finish(complete);
  if (!s.model) throw RunError("internal error: a scene without problems built no model");
  return s;
}

}  // namespace orbita::sim
