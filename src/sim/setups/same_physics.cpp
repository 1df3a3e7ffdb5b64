#include "setups/same_physics.hpp"

#include <array>
#include <string_view>

namespace orbita::sim {

namespace {

constexpr std::array<std::string_view, 8> kPhysicsTables = {
    "sph", "eos", "integrator", "external", "gravity", "nbody", "sinks", "bodies"};

std::string_view table_of(std::string_view key) {
  return key.substr(0, key.find('.'));
}

bool is_physics(std::string_view key) {
  for (auto t : kPhysicsTables)
    if (table_of(key) == t) return true;
  return false;
}

// The physics keys, with disabled [gravity] and [sinks] tables left out.
std::map<std::string, std::string> physics_keys(std::map<std::string, std::string> all,
                                                bool has_points) {
  auto enabled = [&](const char* key) {
    const auto it = all.find(key);
    return it != all.end() && it->second == "true";
  };
  const bool gravity = enabled("gravity.enabled") || has_points;
  const bool sinks = enabled("sinks.enabled");
  std::map<std::string, std::string> out;
  for (auto& [k, v] : all) {
    if (!is_physics(k)) continue;
    if ((table_of(k) == "gravity" && !gravity) || (table_of(k) == "sinks" && !sinks)) continue;
    out.emplace(k, std::move(v));
  }
  return out;
}

}  // namespace

std::optional<std::string> physics_difference(
    const std::vector<std::pair<std::string, std::string>>& run,
    const std::map<std::string, std::string>& original, bool has_points) {
  if (const auto it = original.find("setup.type");
      it != original.end() && (it->second == "\"cloud\"" || it->second == "\"disc\""))
    return "the original's setup " + it->second + " set part of its physics itself";
  const auto here = physics_keys({run.begin(), run.end()}, has_points);
  const auto there = physics_keys(original, has_points);
  for (const auto& [k, v] : here) {
    const auto it = there.find(k);
    if (it == there.end()) return k + " = " + v + " here, absent in the original";
    if (it->second != v) return k + ": " + v + " here, " + it->second + " in the original";
  }
  for (const auto& [k, v] : there)
    if (!here.count(k)) return k + " = " + v + " in the original, absent here";
  return std::nullopt;
}

}  // namespace orbita::sim
