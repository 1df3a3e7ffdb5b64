// Field names, case-insensitive matching and SPLASH-style aliases (field_names.hpp).
#include "orbita/maps/field_names.hpp"

#include <array>
#include <cctype>
#include <optional>

#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::maps {
namespace {

// Components by their own name: (alias, dataset, component; 3 = norm).
struct ComponentAlias {
  const char* alias;
  const char* field;
  int component;
};
constexpr std::array<ComponentAlias, 10> kComponentAliases{{{"vx", "Velocities", 0},
                                                            {"vy", "Velocities", 1},
                                                            {"vz", "Velocities", 2},
                                                            {"speed", "Velocities", 3},
                                                            {"ax", "Acceleration", 0},
                                                            {"ay", "Acceleration", 1},
                                                            {"az", "Acceleration", 2},
                                                            {"x", "Coordinates", 0},
                                                            {"y", "Coordinates", 1},
                                                            {"z", "Coordinates", 2}}};
constexpr std::array<const char*, 4> kSuffixes{"x", "y", "z", "norm"};

// The gas fields every Orbita snapshot holds (GasParticles::view), for canonical_field.
const std::vector<FieldEntry>& standard_fields() {
  static const std::vector<FieldEntry> f{
      {"Coordinates", 3}, {"Velocities", 3}, {"Masses", 1},         {"SmoothingLength", 1},
      {"Density", 1},     {"Pressure", 1},   {"InternalEnergy", 1}, {"Acceleration", 3}};
  return f;
}

// Lower case without '_', '-' and spaces: "Internal_Energy" and "internalenergy" are one name.
std::string normalise(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != '_' && c != '-' && c != ' ') out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

const FieldEntry* find_base(const std::vector<FieldEntry>& gas, const std::string& base) {
  for (const auto& f : gas)
    if (f.name == base) return &f;
  const std::string n = normalise(base);
  for (const auto& f : gas)
    if (normalise(f.name) == n) return &f;
  for (const auto& [alias, target] : field_aliases())
    if (normalise(alias) == n)
      for (const auto& f : gas)
        if (f.name == target) return &f;
  return nullptr;
}

struct Request {
  std::string base;
  int component = -1;  // -1 none, 0..2, 3 norm
};

Request split(const std::string& requested) {
  const std::string n = normalise(requested);
  for (const auto& c : kComponentAliases)
    if (n == c.alias) return {c.field, c.component};
  if (const auto dot = requested.rfind('.'); dot != std::string::npos) {
    const std::string suffix = normalise(requested.substr(dot + 1));
    for (std::size_t k = 0; k < kSuffixes.size(); ++k)
      if (suffix == kSuffixes[k]) return {requested.substr(0, dot), int(k)};
  }
  return {requested, -1};
}

std::string with_suffix(const std::string& name, int component) {
  return component < 0 ? name : name + "." + kSuffixes[std::size_t(component)];
}

std::string unknown_message(const std::vector<FieldEntry>& gas, const std::string& requested,
                            const Request& r) {
  std::string names, aliases;
  std::vector<std::string> candidates;  // normalised
  std::vector<std::string> targets;     // what each candidate stands for
  for (const auto& f : gas) {
    names += (names.empty() ? "" : ", ") + f.name;
    candidates.push_back(normalise(f.name));
    targets.push_back(f.name);
    std::string mine;
    for (const auto& [alias, target] : field_aliases())
      if (target == f.name) {
        mine += (mine.empty() ? "" : ", ") + alias;
        candidates.push_back(normalise(alias));
        targets.push_back(f.name);
      }
    if (!mine.empty()) aliases += (aliases.empty() ? "" : "; ") + mine + " = " + f.name;
  }
  std::string msg = "render: gas has no field '" + requested + "' (available: " + names;
  if (!aliases.empty()) msg += "; aliases: " + aliases;
  msg += "; vectors take .x, .y, .z or .norm, or vx, vy, vz, speed)";
  if (auto best = closest_match(normalise(r.base), candidates)) {
    for (std::size_t k = 0; k < candidates.size(); ++k)
      if (candidates[k] == *best) {
        msg += "; did you mean '" + with_suffix(targets[k], r.component) + "'?";
        break;
      }
  }
  return msg;
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& field_aliases() {
  static const std::vector<std::pair<std::string, std::string>> a{
      {"rho", "Density"},       {"dens", "Density"},
      {"u", "InternalEnergy"},  {"utherm", "InternalEnergy"},
      {"h", "SmoothingLength"}, {"hsml", "SmoothingLength"},
      {"P", "Pressure"},        {"pr", "Pressure"},
      {"pres", "Pressure"},     {"v", "Velocities"},
      {"vel", "Velocities"},    {"velocity", "Velocities"},
      {"m", "Masses"},          {"mass", "Masses"},
      {"pos", "Coordinates"},   {"position", "Coordinates"},
      {"r", "Coordinates"},     {"a", "Acceleration"},
      {"acc", "Acceleration"},  {"accel", "Acceleration"}};
  return a;
}

std::vector<FieldEntry> field_entries(const ParticleGroupView& gas) {
  std::vector<FieldEntry> out;
  for (const auto& f : gas.fields) out.push_back({f.info.name, f.components});
  return out;
}

std::string canonical_field(const std::string& requested) {
  const Request r = split(requested);
  const FieldEntry* f = find_base(standard_fields(), r.base);
  if (!f || (f->components == 1) != (r.component < 0)) return requested;
  return with_suffix(f->name, r.component);
}

std::string resolve_field(const std::vector<FieldEntry>& gas, const std::string& requested) {
  const Request r = split(requested);
  const FieldEntry* f = find_base(gas, r.base);
  if (!f) throw InputError(unknown_message(gas, requested, r));
  if (f->components == 3 && r.component < 0)
    throw InputError("render: field '" + f->name + "' is a vector: use " + f->name +
                     ".x, .y, .z or .norm");
  if (f->components != 3 && r.component >= 0)
    throw InputError("render: field '" + f->name + "' is a scalar: drop the component suffix");
  return with_suffix(f->name, r.component);
}

}  // namespace orbita::maps
