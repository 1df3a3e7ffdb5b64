// Section: typed reads of one table, each recorded as known with its resolved value.
#include <cmath>
#include <sstream>

#include "config_state.hpp"
#include "orbita/core/config.hpp"

namespace orbita {

namespace {

std::string type_name(const toml::value& v) {
  std::ostringstream s;
  s << v.type();
  return s.str();
}

std::string shorten(const toml::value& v) {
  std::string s = toml::format(v);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

}  // namespace

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return true;
}

std::string Bounds::describe() const {
  std::ostringstream s;
  s.precision(12);
  if (lo && hi)
    s << "in " << (lo_open ? "(" : "[") << *lo << ", " << *hi << (hi_open ? ")" : "]");
  else if (lo)
    s << (lo_open ? "> " : ">= ") << *lo;
  else if (hi)
    s << (hi_open ? "< " : "<= ") << *hi;
  else
    s << "finite";
  return s.str();
}

bool Section::has(std::string_view key) const {
  return state_->find(detail::join_path(path_, key)) != nullptr;
}

std::string Section::where(std::string_view key) const {
  if (!key.empty())
    if (const auto* v = state_->find(detail::join_path(path_, key))) return state_->where(*v);
  if (!path_.empty())
    if (const auto* t = state_->find(path_)) return state_->where(*t);
  return state_->file;
}

void Section::fail_missing(std::string_view key, const std::string& what) const {
  // A required key is absent: if the table holds a near miss (a typo), point at it.
  std::string msg = "missing (" + what + " is required)";
  if (const auto* t = path_.empty() ? &state_->doc : state_->find(path_); t && t->is_table()) {
    std::vector<std::string> siblings;
    for (const auto& [k, v] : t->as_table()) siblings.push_back(k);
    if (auto near = closest_match(key, siblings)) {
      const auto* v = state_->find(detail::join_path(path_, *near));
      msg += "; found '" + *near + "' at " + state_->where(*v) + ": did you mean '" +
             detail::join_path(path_, key) + "'?";
    }
  }
  fail(key, msg);
}

void Section::fail(std::string_view key, const std::string& message) const {
  throw ConfigError(where(key), detail::join_path(path_, key), message);
}

double Section::number(std::string_view key, double fallback, Bounds b) {
  auto v = optional_number(key, b);
  if (v) return *v;
  state_->record(detail::join_path(path_, key), toml::value(fallback));
  return fallback;
}

double Section::number(std::string_view key, Bounds b) {
  auto v = optional_number(key, b);
  if (!v) {
    state_->mark_known(detail::join_path(path_, key));
    fail_missing(key, "a number " + b.describe());
  }
  return *v;
}

std::optional<double> Section::optional_number(std::string_view key, Bounds b) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (!v) return std::nullopt;
  double x;
  if (v->is_floating())
    x = v->as_floating();
  else if (v->is_integer())
    x = static_cast<double>(v->as_integer());
  else
    fail(key, "expected a number, got " + type_name(*v) + " " + shorten(*v));
  if (!b.contains(x)) fail(key, "must be " + b.describe() + " (got " + shorten(*v) + ")");
  state_->record(full, toml::value(x));
  return x;
}

std::int64_t Section::integer(std::string_view key, std::int64_t fallback, Bounds b) {
  if (!has(key)) {
    state_->record(detail::join_path(path_, key), toml::value(fallback));
    return fallback;
  }
  return integer(key, b);
}

std::int64_t Section::integer(std::string_view key, Bounds b) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (!v) fail_missing(key, "an integer " + b.describe());
  if (!v->is_integer()) fail(key, "expected an integer, got " + type_name(*v) + " " + shorten(*v));
  const std::int64_t x = v->as_integer();
  if (!b.contains(static_cast<double>(x)))
    fail(key, "must be " + b.describe() + " (got " + shorten(*v) + ")");
  state_->record(full, *v);
  return x;
}

bool Section::boolean(std::string_view key, bool fallback) {
  const std::string full = detail::join_path(path_, key);
  const toml::value* v = state_->find(full);
  if (!v) {
    state_->record(full, toml::value(fallback));
    return fallback;
  }
  if (!v->is_boolean())
    fail(key, "expected true or false, got " + type_name(*v) + " " + shorten(*v));
  state_->record(full, *v);
  return v->as_boolean();
}

std::string Section::string(std::string_view key, const std::string& fallback) {
  if (!has(key)) {
    state_->record(detail::join_path(path_, key), toml::value(fallback));
    return fallback;
  }
  return string(key);
}

std::string Section::string(std::string_view key) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (!v) fail_missing(key, "a string");
  if (!v->is_string()) fail(key, "expected a string, got " + type_name(*v) + " " + shorten(*v));
  state_->record(full, *v);
  return v->as_string().str;
}

std::vector<double> Section::numbers(std::string_view key, const std::vector<double>& fallback) {
  const std::string full = detail::join_path(path_, key);
  const toml::value* v = state_->find(full);
  if (!v) {
    toml::array a;
    for (double x : fallback) a.emplace_back(x);
    state_->record(full, toml::value(a));
    return fallback;
  }
  if (!v->is_array()) fail(key, "expected an array of numbers, got " + type_name(*v));
  std::vector<double> out;
  toml::array resolved;
  for (const auto& e : v->as_array()) {
    if (e.is_floating())
      out.push_back(e.as_floating());
    else if (e.is_integer())
      out.push_back(static_cast<double>(e.as_integer()));
    else
      fail(key, "expected an array of numbers, found element " + shorten(e));
    if (!std::isfinite(out.back())) fail(key, "elements must be finite");
    resolved.emplace_back(out.back());
  }
  state_->record(full, toml::value(resolved));
  return out;
}

Vec3 Section::vec3(std::string_view key, const Vec3& fallback) {
  if (!has(key)) {
    numbers(key, {fallback.x(), fallback.y(), fallback.z()});
    return fallback;
  }
  return vec3(key);
}

Vec3 Section::vec3(std::string_view key) {
  state_->mark_known(detail::join_path(path_, key));
  if (!has(key)) fail_missing(key, "a 3-vector [x, y, z]");
  const auto v = numbers(key, {});
  if (v.size() != 3) fail(key, "expected 3 numbers [x, y, z], got " + std::to_string(v.size()));
  return Vec3(v[0], v[1], v[2]);
}

std::string Section::choice_string(std::string_view key, std::string_view fallback,
                                   const std::vector<std::string_view>& names) {
  const std::string picked = string(key, std::string(fallback));
  for (auto n : names)
    if (n == picked) return picked;
  std::vector<std::string> cands(names.begin(), names.end());
  std::string list;
  for (auto n : names) list += (list.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  std::string msg = "unknown choice \"" + picked + "\" (one of " + list + ")";
  if (auto best = closest_match(picked, cands)) msg += "; did you mean \"" + *best + "\"?";
  fail(key, msg);
}

Section Section::section(std::string_view key) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  if (const auto* v = state_->find(full); v && !v->is_table())
    fail(key, "expected a table [" + full + "], got " + type_name(*v));
  return Section(state_, full);
}

std::vector<Section> Section::array_of_tables(std::string_view key) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  std::vector<Section> out;
  const toml::value* v = state_->find(full);
  if (!v) return out;
  if (!v->is_array())
    fail(key, "expected an array of tables [[" + full + "]], got " + type_name(*v));
  const auto& arr = v->as_array();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].is_table()) fail(key, "element " + std::to_string(i) + " is not a table");
    out.push_back(Section(state_, full + "[" + std::to_string(i) + "]"));
  }
  return out;
}

}  // namespace orbita
