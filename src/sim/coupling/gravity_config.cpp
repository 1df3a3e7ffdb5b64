#include "orbita/sim/coupling/gravity_config.hpp"

namespace orbita::sim::coupling {

GravityConfig read_gravity_config(Section root, const sph::SphOptions& o) {
  GravityConfig c;
  Section s = root.section("gravity");
  c.enabled = s.boolean("enabled", root.has("gravity"));
  c.method = s.choice<GravityMethod>(
      "method", "tree", {{"tree", GravityMethod::tree}, {"direct", GravityMethod::direct}});
  c.tree = gravity::read_tree_options(s);
  c.tree.G = 1.0;
  c.tree.kernel = o.kernel;
  c.tree.validate();
  c.point_softening = s.number("point_softening", 0.0, Bounds::non_negative());
  return c;
}

}  // namespace orbita::sim::coupling
