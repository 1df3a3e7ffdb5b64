#include "snapshot_box.hpp"

#include <cstdlib>
#include <sstream>

namespace orbita::maps::detail {
namespace {

std::string unquote(std::string v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

double number(const io::Snapshot& s, const std::string& key, double fallback) {
  const std::string v = s.parameter(key);
  if (v.empty()) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  return end == v.c_str() ? fallback : x;
}

// A TOML array literal "[a, b, c]" of three numbers, or `fallback`.
std::array<double, 3> vec3(const io::Snapshot& s, const std::string& key,
                           std::array<double, 3> fallback) {
  std::string v = s.parameter(key);
  if (v.size() < 2 || v.front() != '[' || v.back() != ']') return fallback;
  for (char& c : v)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::istringstream in(v);
  std::array<double, 3> out{};
  for (double& x : out)
    if (!(in >> x)) return fallback;
  return out;
}

}  // namespace

std::optional<PeriodicBox> snapshot_box(const io::Snapshot& s, Axis axis) {
  const std::string type = unquote(s.parameter("setup.type"));
  std::array<double, 3> lo{}, hi{};
  std::array<bool, 3> periodic{};
  if (s.domain.any_periodic()) {
    lo = s.domain.lo, hi = s.domain.hi, periodic = s.domain.periodic;
  } else if (s.domain.hi != s.domain.lo) {
    return std::nullopt;  // the header says: open boundaries
  } else if (type == "uniform" || type == "sedov") {
    lo = vec3(s, "setup.box_lo", {-0.5, -0.5, -0.5});
    hi = vec3(s, "setup.box_hi", {0.5, 0.5, 0.5});
    const int dim = type == "sedov" ? 3 : int(number(s, "setup.dim", 3));
    for (int a = 0; a < 3; ++a) periodic[a] = a < dim;
  } else if (type == "sod" && int(number(s, "setup.dim", 1)) == 3) {
    const double w = number(s, "setup.width", 0.125);  // SodParams::width
    lo = {-1, 0, 0}, hi = {1, w, w};
    periodic = {true, true, true};
  } else {
    return std::nullopt;
  }
  if (s.points.count > 0) return std::nullopt;  // bodies need open boxes (coupled model)
  const PlaneAxes ax = plane_axes(axis);
  const int order[3] = {ax.u, ax.v, ax.w};
  PeriodicBox b;
  for (int d = 0; d < 3; ++d)
    b.lo[d] = lo[order[d]], b.hi[d] = hi[order[d]], b.periodic[d] = periodic[order[d]];
  return b;
}

}  // namespace orbita::maps::detail
