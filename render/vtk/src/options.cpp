// The colour range option and the checks of a whole render request (options.hpp).
#include "orbita/render/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "orbita/core/errors.hpp"

namespace orbita::render {
namespace {

double parse_number(const std::string& s, const std::string& whole) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    throw InputError("render: --range '" + whole + "': '" + s + "' is not a finite number");
  return v;
}

}  // namespace

std::pair<double, double> parse_range(const std::string& s) {
  const auto colon = s.find(':');
  if (colon == std::string::npos || s.find(':', colon + 1) != std::string::npos)
    throw InputError("render: --range '" + s + "' must be lo:hi");
  const double lo = parse_number(s.substr(0, colon), s);
  const double hi = parse_number(s.substr(colon + 1), s);
  if (!(lo < hi)) throw InputError("render: --range '" + s + "' needs lo < hi");
  return {lo, hi};
}

void validate(const RenderOptions& o) {
  maps::validate(o);
  if (o.range && !(o.range->first < o.range->second))
    throw InputError("render: --range needs lo < hi");
  if (!std::isfinite(o.camera_orbit_deg))
    throw InputError("render: --orbit must be a finite number of degrees");
  if (!(std::abs(o.camera_elevation_deg) <= 89))
    throw InputError("render: --elevation must be within -89..89 degrees");
  if (o.range && o.log && o.range->first <= 0)
    throw InputError(
        "render: --log needs a positive --range (got lo = " + std::to_string(o.range->first) + ")");
}

}  // namespace orbita::render
