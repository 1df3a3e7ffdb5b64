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

bool Section::is_array(std::string_view key) const {
  const auto* v = state_->find(detail::join_path(path_, key));
  return v && v->is_array();
}

std::string Section::where(std::string_view key) const {
  if (!key.empty())
    if (const auto* v = state_->find(detail::join_path(path_, key))) return state_->where(*v);
  if (!path_.empty())
    if (const auto* t = state_->find(path_)) return state_->where(*t);
  return state_->file;
}

void Section::report_missing(std::string_view key, const std::string& what) const {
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
  report(key, msg);
}

void Section::report(std::string_view key, const std::string& message) const {
  state_->report(where(key), detail::join_path(path_, key), message);
}

void Section::fail(std::string_view key, const std::string& message) const {
  report(key, message);
  throw ConfigError(where(key), detail::join_path(path_, key), message);
}

bool Section::has_problems() const {
  if (path_.empty()) return !state_->problems.empty();
  for (const auto& k : state_->problem_keys)
    if (k.size() > path_.size() && k.compare(0, path_.size(), path_) == 0 &&
        (k[path_.size()] == '.' || k[path_.size()] == '['))
      return true;
  return false;
}

namespace {

// A value in `b` for a required key that is missing or wrong: reading goes on with it, and the
// load fails at Config::finish with the problem recorded.
double placeholder(const Bounds& b) {
  if (b.contains(1.0)) return 1.0;
  if (b.lo && b.hi) return 0.5 * (*b.lo + *b.hi);
  if (b.lo) return *b.lo + 1.0;
  if (b.hi) return *b.hi - 1.0;
  return 1.0;
}

}  // namespace

double Section::number(std::string_view key, double fallback, Bounds b) {
  auto v = optional_number(key, b);
  if (v) return *v;
  state_->record(detail::join_path(path_, key), toml::value(fallback));
  return fallback;
}

double Section::number(std::string_view key, Bounds b) {
  auto v = optional_number(key, b);
  if (v) return *v;
  state_->mark_known(detail::join_path(path_, key));
  report_missing(key, "a number " + b.describe());
  return placeholder(b);
}

std::optional<double> Section::optional_number(std::string_view key, Bounds b) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (!v) return std::nullopt;
  double x;
  if (v->is_floating()) {
    x = v->as_floating();
  } else if (v->is_integer()) {
    x = static_cast<double>(v->as_integer());
  } else {
    report(key, "expected a number, got " + type_name(*v) + " " + shorten(*v));
    return std::nullopt;
  }
  if (!b.contains(x)) {
    report(key, "must be " + b.describe() + " (got " + shorten(*v) + ")");
    return std::nullopt;
  }
  state_->record(full, toml::value(x));
  return x;
}

std::optional<std::int64_t> Section::optional_integer(std::string_view key, Bounds b) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (!v) return std::nullopt;
  if (!v->is_integer()) {
    report(key, "expected an integer, got " + type_name(*v) + " " + shorten(*v));
    return std::nullopt;
  }
  const std::int64_t x = v->as_integer();
  if (!b.contains(static_cast<double>(x))) {
    report(key, "must be " + b.describe() + " (got " + shorten(*v) + ")");
    return std::nullopt;
  }
  state_->record(full, *v);
  return x;
}

std::int64_t Section::integer(std::string_view key, std::int64_t fallback, Bounds b) {
  if (auto x = optional_integer(key, b)) return *x;
  state_->record(detail::join_path(path_, key), toml::value(fallback));
  return fallback;
}

std::int64_t Section::integer(std::string_view key, Bounds b) {
  if (auto x = optional_integer(key, b)) return *x;
  report_missing(key, "an integer " + b.describe());
  return static_cast<std::int64_t>(std::ceil(placeholder(b)));
}

bool Section::boolean(std::string_view key, bool fallback) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (v && !v->is_boolean())
    report(key, "expected true or false, got " + type_name(*v) + " " + shorten(*v));
  if (!v || !v->is_boolean()) {
    state_->record(full, toml::value(fallback));
    return fallback;
  }
  state_->record(full, *v);
  return v->as_boolean();
}

std::string Section::string(std::string_view key, const std::string& fallback) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (v && !v->is_string())
    report(key, "expected a string, got " + type_name(*v) + " " + shorten(*v));
  if (!v || !v->is_string()) {
    state_->record(full, toml::value(fallback));
    return fallback;
  }
  state_->record(full, *v);
  return v->as_string().str;
}

std::string Section::string(std::string_view key) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  if (!v) report_missing(key, "a string");
  return string(key, std::string());
}

std::vector<double> Section::numbers(std::string_view key, const std::vector<double>& fallback) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  const toml::value* v = state_->find(full);
  auto use_fallback = [&] {
    toml::array a;
    for (double x : fallback) a.emplace_back(x);
    state_->record(full, toml::value(a));
    return fallback;
  };
  if (!v) return use_fallback();
  if (!v->is_array()) {
    report(key, "expected an array of numbers, got " + type_name(*v) + " " + shorten(*v));
    return use_fallback();
  }
  std::vector<double> out;
  toml::array resolved;
  for (const auto& e : v->as_array()) {
    if (e.is_floating()) {
      out.push_back(e.as_floating());
    } else if (e.is_integer()) {
      out.push_back(static_cast<double>(e.as_integer()));
    } else {
      report(key, "expected an array of numbers, found element " + shorten(e));
      return use_fallback();
    }
    if (!std::isfinite(out.back())) {
      report(key, "elements must be finite (got " + shorten(e) + ")");
      return use_fallback();
    }
    resolved.emplace_back(out.back());
  }
  state_->record(full, toml::value(resolved));
  return out;
}

Vec3 Section::vec3(std::string_view key, const Vec3& fallback) {
  const auto v = numbers(key, {fallback.x(), fallback.y(), fallback.z()});
  if (v.size() == 3) return Vec3(v[0], v[1], v[2]);
  report(key, "expected 3 numbers [x, y, z], got " + std::to_string(v.size()));
  return fallback;
}

Vec3 Section::vec3(std::string_view key) {
  state_->mark_known(detail::join_path(path_, key));
  if (!has(key)) {
    report_missing(key, "a 3-vector [x, y, z]");
    return Vec3::Zero();
  }
  return vec3(key, Vec3::Zero());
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
  report(key, msg);
  return std::string(fallback);
}

Section Section::section(std::string_view key) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  if (const auto* v = state_->find(full); v && !v->is_table())
    report(key, "expected a table [" + full + "], got " + type_name(*v));
  return Section(state_, full);
}

std::vector<Section> Section::array_of_tables(std::string_view key) {
  const std::string full = detail::join_path(path_, key);
  state_->mark_known(full);
  std::vector<Section> out;
  const toml::value* v = state_->find(full);
  if (!v) return out;
  if (!v->is_array()) {
    report(key, "expected an array of tables [[" + full + "]], got " + type_name(*v));
    return out;
  }
  const auto& arr = v->as_array();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].is_table()) {
      report(key, "element " + std::to_string(i) + " is not a table");
      return {};
    }
    out.push_back(Section(state_, full + "[" + std::to_string(i) + "]"));
  }
  return out;
}

}  // namespace orbita
