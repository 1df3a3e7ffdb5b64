// Loading and validating a scene: every component reads its keys, then unknown keys are errors.
#include "orbita/core/errors.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::sim {

namespace {
RunOptions read_run_options(Section root, const std::string& scene_name) {
  RunOptions o;
  Section run = root.section("run");
  o.t_end = run.number("t_end", Bounds::positive());
  o.max_steps = run.integer("max_steps", 0, Bounds::non_negative());
  Section out = root.section("output");
  o.out_dir = out.string("dir", "runs/" + scene_name);
  o.snapshot_every = out.number("snapshot_every", o.t_end / 50.0, Bounds::positive());
  o.timeseries_every = out.integer("timeseries_every", 1, Bounds::at_least(1));
  o.checkpoint = out.boolean("checkpoint", true);
  return o;
}
}  // namespace

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Scene s{file, file.stem().string(), Config::load(file), {}, {}, nullptr};
  for (const auto& o : overrides) s.config.set(o);
  Section root = s.config.root();
  root.string("title", s.name);
  root.string("description", "");
  s.units = UnitSystem::from_config(root.section("units"));
  s.run = read_run_options(root, s.name);
  s.model = make_model(root, s.units);
  s.config.finish();
  return s;
}

}  // namespace orbita::sim
