// Validation of the gravity options.
#include "orbita/gravity/options.hpp"

#include <cmath>
#include <string>

#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::gravity {

void TreeOptions::validate() const {
  if (!(theta >= 0.0 && theta <= 1.0))
    throw InputError("gravity: theta must be in [0, 1], got " + std::to_string(theta));
  if (!(G > 0.0 && std::isfinite(G))) throw InputError("gravity: G must be positive and finite");
  if (leaf_size < 1 || leaf_size > 64)
    throw InputError("gravity: leaf_size must be in [1, 64], got " + std::to_string(leaf_size));
  if (group_size < 1 || group_size > 1024)
    throw InputError("gravity: group_size must be in [1, 1024], got " + std::to_string(group_size));
}

const char* to_string(Softening s) {
  switch (s) {
    case Softening::newtonian:
      return "newtonian";
    case Softening::kernel:
      return "kernel";
  }
  return "?";
}

TreeOptions read_tree_options(Section& s) {
  TreeOptions o;
  o.theta = s.number("theta", o.theta, Bounds::between(0.0, 1.0));
  o.softening = s.choice<Softening>(
      "softening", "kernel", {{"kernel", Softening::kernel}, {"newtonian", Softening::newtonian}});
  o.grad_h = s.boolean("grad_h", o.grad_h);
  o.leaf_size = static_cast<int>(s.integer("leaf_size", o.leaf_size, Bounds::between(1, 64)));
  o.group_size = static_cast<int>(s.integer("group_size", o.group_size, Bounds::between(1, 1024)));
  o.validate();
  return o;
}

}  // namespace orbita::gravity
