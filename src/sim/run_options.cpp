// The [run] and [output] tables: when a run stops, where its files go, how often they are written.
#include "orbita/sim/run_options.hpp"

#include <cmath>
#include <cstdlib>

#include "orbita/core/errors.hpp"

namespace orbita::sim {

double parse_wall_duration(const Section& table, std::string_view key, const std::string& text) {
  if (text == "off") return 0;
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  const std::string unit(end);
  double scale = 0;
  if (unit == "s")
    scale = 1;
  else if (unit == "min")
    scale = 60;
  else if (unit == "h")
    scale = 3600;
  if (end == begin || scale == 0 || !std::isfinite(value) || value <= 0)
    table.fail(key,
               "expected a positive wall-clock duration with a unit s, min or h (\"90s\", "
               "\"30min\", \"1.5h\") or \"off\", got \"" +
                   text + "\"");
  return value * scale;
}

RunOptions read_run(Section root) {
  RunOptions o;
  Section run = root.section("run");
  o.t_end = run.number("t_end", Bounds::positive());
  o.max_steps = run.integer("max_steps", 0, Bounds::non_negative());
  // Optional keys are recorded in the resolved scene only when given (outputs of scenes without
  // them stay byte for byte what they were).
  o.max_energy_error = run.optional_number("max_energy_error", Bounds::non_negative()).value_or(0);
  return o;
}

OutputOptions read_output(Section root, const std::string& scene_name, double t_end) {
  OutputOptions o;
  Section out = root.section("output");
  if (out.has("dir")) o.dir_where = out.where("dir");
  o.dir = out.string("dir", "runs/" + scene_name);
  o.snapshot_every = out.number("snapshot_every", t_end / 50.0, Bounds::positive());
  o.timeseries_every = out.integer("timeseries_every", 1, Bounds::at_least(1));
  o.checkpoint = out.boolean("checkpoint", true);
  if (out.has("checkpoint_every_wall"))
    o.checkpoint_every_wall =
        parse_wall_duration(out, "checkpoint_every_wall", out.string("checkpoint_every_wall"));
  return o;
}

}  // namespace orbita::sim
