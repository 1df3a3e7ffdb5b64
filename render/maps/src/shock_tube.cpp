#include "orbita/maps/shock_tube.hpp"

#include "orbita/maps/scene_parameter.hpp"

namespace orbita::maps {

bool is_shock_tube(const io::Snapshot& s) {
  return setup_type(s) == "sod";
}

std::optional<analysis::ExactRiemann> shock_tube_exact(const io::Snapshot& s) {
  if (!is_shock_tube(s)) return std::nullopt;
  const double gamma = number_parameter(s, "eos.gamma");
  const analysis::Primitive L{number_parameter(s, "setup.rho_left"), 0.0,
                              number_parameter(s, "setup.P_left")};
  const analysis::Primitive R{number_parameter(s, "setup.rho_right"), 0.0,
                              number_parameter(s, "setup.P_right")};
  return analysis::ExactRiemann(L, R, gamma);
}

analysis::Primitive tube_exact(const analysis::ExactRiemann& ex,
                               const analysis::ExactRiemann& mirror, double x, double t) {
  // At t = 0 the similarity variable is +-infinity on either side of each interface.
  auto xi = [t](double d) { return t > 0 ? d / t : (d < 0 ? -1e300 : 1e300); };
  if (x > 0.5) return mirror.sample(xi(x - 1.0));
  if (x < -0.5) return mirror.sample(xi(x + 1.0));
  return ex.sample(xi(x));
}

}  // namespace orbita::maps
