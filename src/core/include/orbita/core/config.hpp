#pragma once
// Typed, validated access to a scene file (TOML).
//
// A `Config` owns the parsed document plus the `--set` overrides. Components read their options
// through `Section` views; every read records the key as known and its resolved value (defaults
// filled in). A read that finds a problem (wrong type, out of range, unknown choice, missing)
// records it and returns the default (or, for a required key, a placeholder in range), so that
// reading goes on and finds the other problems; a component's cross-key check does the same with
// `report()`, or `fail()` where it cannot go on. `Config::finish()` then throws one ConfigErrors
// with every problem and every key nobody asked for ("did you mean"); `resolved_toml()` gives the
// configuration as it was used.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "orbita/core/errors.hpp"
#include "orbita/core/vec3.hpp"

namespace orbita {

// Allowed interval of a numeric key. Empty bounds accept any finite value.
struct Bounds {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  static Bounds any() { return {}; }
  static Bounds positive() { return {0.0, std::nullopt, true, false}; }
  static Bounds non_negative() { return {0.0, std::nullopt, false, false}; }
  static Bounds at_least(double v) { return {v, std::nullopt, false, false}; }
  static Bounds between(double a, double b) { return {a, b, false, false}; }
  bool contains(double v) const;
  std::string describe() const;
};

namespace detail {
struct ConfigState;
}

class Section;

class Config {
 public:
  // Parses `path`; a syntax error or a missing file throws FileError naming file and line.
  static Config load(const std::filesystem::path& path);
  // Parses TOML text; `name` stands for the file name in messages.
  static Config parse(const std::string& text, const std::string& name);

  // Applies "dotted.key=value" (value parsed as TOML, else taken as a string). Array elements are
  // addressed by index: "bodies.1.mass=0.001". "key=" with nothing after '=' removes the key
  // (absent: nothing happens). Throws ConfigError on a malformed assignment.
  void set(std::string_view assignment);

  Section root();
  // Whether any read or check has recorded a problem.
  bool has_problems() const;
  // Records a problem found outside a Section (e.g. a ConfigError thrown by a component).
  void add_problem(const ConfigError& e);
  // Throws ConfigErrors with every recorded problem and every unknown key, if there is any.
  // `complete` = false when reading stopped early (a fatal problem): keys after that point were
  // never asked for, so only the unknown keys that look like typos of read keys are named.
  void finish(bool complete = true) const;
  // Every unknown key, as messages (for `orbita check`, which lists them all).
  std::vector<std::string> unknown_keys() const;

  // The configuration as used: every key read, with defaults filled in and overrides applied.
  std::string resolved_toml() const;
  // The same as flat (dotted key, TOML value text) pairs, in the order the keys were read.
  std::vector<std::pair<std::string, std::string>> resolved_flat() const;
  const std::string& file_name() const;

 private:
  explicit Config(std::shared_ptr<detail::ConfigState> s) : state_(std::move(s)) {}
  std::shared_ptr<detail::ConfigState> state_;
};

// A view of one table of the scene ("nbody", "bodies[2]", or the root).
class Section {
 public:
  const std::string& path() const { return path_; }
  bool has(std::string_view key) const;
  // Whether the sub-table `key` is present in the document.
  bool has_section(std::string_view key) const { return has(key); }
  // Whether `key` is present and an array ([[key]] tables, or a TOML array).
  bool is_array(std::string_view key) const;

  double number(std::string_view key, double fallback, Bounds b = {});
  double number(std::string_view key, Bounds b = {});  // required
  std::optional<double> optional_number(std::string_view key, Bounds b = {});
  std::int64_t integer(std::string_view key, std::int64_t fallback, Bounds b = {});
  std::int64_t integer(std::string_view key, Bounds b = {});
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, const std::string& fallback);
  std::string string(std::string_view key);
  Vec3 vec3(std::string_view key, const Vec3& fallback);
  Vec3 vec3(std::string_view key);
  std::vector<double> numbers(std::string_view key, const std::vector<double>& fallback);

  // A string key restricted to named choices, mapped to an enum (or any value type).
  template <class E>
  E choice(std::string_view key, std::string_view fallback,
           std::initializer_list<std::pair<std::string_view, E>> options);

  Section section(std::string_view key);                       // absent -> empty table
  std::vector<Section> array_of_tables(std::string_view key);  // [[key]] tables

  // "file:line" of a key (or of this table when key is empty) for messages of later checks.
  std::string where(std::string_view key = {}) const;
  // Records a problem with `key` and goes on (for cross-key checks done by components; the
  // caller continues with a value it can use, the load fails at Config::finish).
  void report(std::string_view key, const std::string& message) const;
  // Records a problem with `key` and throws it as ConfigError: reading cannot go on.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // Whether a problem has been recorded for a key of this table (or of its sub-tables).
  bool has_problems() const;

 private:
  friend class Config;
  Section(std::shared_ptr<detail::ConfigState> s, std::string path)
      : state_(std::move(s)), path_(std::move(path)) {}
  std::string choice_string(std::string_view key, std::string_view fallback,
                            const std::vector<std::string_view>& names);
  std::optional<std::int64_t> optional_integer(std::string_view key, Bounds b);
  void report_missing(std::string_view key, const std::string& what) const;
  std::shared_ptr<detail::ConfigState> state_;
  std::string path_;
};

template <class E>
E Section::choice(std::string_view key, std::string_view fallback,
                  std::initializer_list<std::pair<std::string_view, E>> options) {
  std::vector<std::string_view> names;
  for (const auto& o : options) names.push_back(o.first);
  const std::string picked = choice_string(key, fallback, names);
  for (const auto& o : options)
    if (o.first == picked) return o.second;
  return options.begin()->second;  // unreachable: choice_string returns a listed name
}

// Edit distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);
// The closest of `candidates` to `word`, if close enough to be a plausible typo.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace orbita
