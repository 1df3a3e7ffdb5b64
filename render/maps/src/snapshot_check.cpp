// Checks of a snapshot's datasets before it is drawn (snapshot_check.hpp).
#include "orbita/maps/snapshot_check.hpp"

#include <cxxabi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <typeinfo>
#include <utility>

#include "orbita/core/errors.hpp"

namespace orbita::maps {
namespace {

std::string non_finite(const io::ParticleGroup& g, const char* group) {
  for (const auto& d : g.fields)
    for (std::size_t k = 0; k < d.values.size(); ++k)
      if (!std::isfinite(d.values[k]))
        return std::string(group) + "/" + d.info.name + " has a non-finite value in row " +
               std::to_string(k / std::size_t(std::max(d.components, 1)));
  return {};
}

// Collisionless particles need Coordinates (3) and Masses (1) to be drawn.
std::string collisionless_damage(const io::ParticleGroup& g, const char* group) {
  if (std::string why = non_finite(g, group); !why.empty()) return why;
  if (g.count == 0) return {};
  for (const auto& [name, components] :
       {std::pair<const char*, int>{"Coordinates", 3}, {"Masses", 1}}) {
    const io::Dataset* d = g.find(name);
    if (!d) return std::string(group) + " has no " + name + " dataset";
    if (d->components != components || d->values.size() != g.count * std::size_t(components))
      return std::string(group) + "/" + name + " does not hold " + std::to_string(components) +
             " values per particle";
  }
  return {};
}

}  // namespace

std::string snapshot_damage(const io::Snapshot& s) {
  if (std::string why = non_finite(s.gas, io::kGasGroup); !why.empty()) return why;
  if (std::string why = non_finite(s.points, io::kPointMassGroup); !why.empty()) return why;
  if (std::string why = collisionless_damage(s.dark_matter, io::kDarkMatterGroup); !why.empty())
    return why;
  if (std::string why = collisionless_damage(s.stars, io::kStarGroup); !why.empty()) return why;
  if (!std::isfinite(s.time)) return "/Header Time is not a finite number";
  if (s.gas.count == 0) return {};
  for (const auto& [name, components] : {std::pair<const char*, int>{"Coordinates", 3},
                                         {"Masses", 1},
                                         {"SmoothingLength", 1},
                                         {"Density", 1}}) {
    const io::Dataset* d = s.gas.find(name);
    if (!d) return std::string(io::kGasGroup) + " has no " + name + " dataset";
    if (d->components != components)
      return std::string(io::kGasGroup) + "/" + name + " has " + std::to_string(d->components) +
             " components, expected " + std::to_string(components);
  }
  const io::Dataset* h = s.gas.find("SmoothingLength");
  for (std::size_t i = 0; i < h->values.size(); ++i)
    if (!(h->values[i] > 0))
      return std::string(io::kGasGroup) + "/SmoothingLength is not positive in row " +
             std::to_string(i);
  return {};
}

std::string exception_reason(const std::exception& e) {
  if (dynamic_cast<const Error*>(&e)) return e.what();
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status), std::free);
  return std::string(status == 0 && name ? name.get() : typeid(e).name()) + ": " + e.what();
}

}  // namespace orbita::maps
