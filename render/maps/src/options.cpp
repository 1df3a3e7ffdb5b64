// Command-line names of the map choices, and the checks of a map request (options.hpp).
#include "orbita/maps/options.hpp"

#include <array>
#include <utility>

#include "orbita/core/errors.hpp"

namespace orbita::maps {
namespace {

template <class E, std::size_t N>
E choose(const std::string& what, const std::string& s,
         const std::array<std::pair<const char*, E>, N>& table) {
  std::string valid;
  for (const auto& [name, value] : table) {
    if (s == name) return value;
    valid += valid.empty() ? name : std::string(", ") + name;
  }
  throw InputError("render: unknown " + what + " '" + s + "' (valid: " + valid + ")");
}

constexpr std::array<std::pair<const char*, Mode>, 6> kModes{{{"slice", Mode::slice},
                                                              {"column", Mode::column},
                                                              {"grid", Mode::grid},
                                                              {"3d", Mode::view3d},
                                                              {"volume", Mode::volume},
                                                              {"profile", Mode::profile}}};
constexpr std::array<std::pair<const char*, Axis>, 3> kAxes{
    {{"x", Axis::x}, {"y", Axis::y}, {"z", Axis::z}}};
constexpr std::array<std::pair<const char*, ColourMap>, 6> kMaps{
    {{"viridis", ColourMap::viridis},
     {"inferno", ColourMap::inferno},
     {"magma", ColourMap::magma},
     {"diverging", ColourMap::diverging},
     {"nebula", ColourMap::nebula},
     {"stellar", ColourMap::stellar}}};

constexpr std::array<std::pair<const char*, ProjectionWeight>, 2> kWeights{
    {{"mass", ProjectionWeight::mass}, {"density", ProjectionWeight::density}}};

template <class E, std::size_t N>
std::string name_of(E e, const std::array<std::pair<const char*, E>, N>& table) {
  for (const auto& [name, value] : table)
    if (value == e) return name;
  return "?";
}

}  // namespace

Mode parse_mode(const std::string& s) {
  return choose("mode", s, kModes);
}
Axis parse_axis(const std::string& s) {
  return choose("axis", s, kAxes);
}
ColourMap parse_colour_map(const std::string& s) {
  return choose("colour map", s, kMaps);
}
ProjectionWeight parse_weight(const std::string& s) {
  return choose("weight", s, kWeights);
}
std::string to_string(Mode m) {
  return name_of(m, kModes);
}
std::string to_string(Axis a) {
  return name_of(a, kAxes);
}
std::string to_string(ColourMap c) {
  return name_of(c, kMaps);
}

void validate(const MapOptions& o) {
  if (o.resolution < 8 || o.resolution > 8192)
    throw InputError("render: --resolution " + std::to_string(o.resolution) +
                     " out of range 8..8192");
  if (o.field.empty()) throw InputError("render: --field is empty");
  if (o.grid_side != 0 && o.grid_side < 2)
    throw InputError("render: --grid-side " + std::to_string(o.grid_side) +
                     " must be at least 2 (0 = automatic)");
}

}  // namespace orbita::maps
