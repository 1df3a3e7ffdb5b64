#pragma once
// Internal state shared by a Config and its Section views (not a public header).
#include <map>
#include <set>
#include <string>
#include <toml.hpp>
#include <vector>

#include "orbita/core/errors.hpp"

namespace orbita::detail {

struct ConfigState {
  toml::value doc;
  std::string file;
  std::set<std::string> known;                  // normalised paths ("bodies[].mass") that were read
  std::vector<std::string> order;               // resolved paths in first-read order
  std::map<std::string, toml::value> resolved;  // path -> value as used
  std::vector<ConfigError> problems;            // every problem found so far, in reading order
  std::set<std::string> problem_keys;           // their keys: one problem per key is reported

  const toml::value* find(const std::string& path) const;
  void record(const std::string& path, const toml::value& v);
  void mark_known(const std::string& path);
  std::string where(const toml::value& v) const;
  // Records a problem unless its key already has one (a bad value often makes the checks that
  // use it fail as well: the first reason is the one worth reading).
  void report(std::string where, std::string key, const std::string& message);
};

// "bodies[3].mass" -> "bodies[].mass"
std::string normalise_path(const std::string& path);
// Splits "a.b[2].c" into {"a", "b", "[2]", "c"}.
std::vector<std::string> split_path(const std::string& path);
std::string join_path(const std::string& parent, std::string_view key);

}  // namespace orbita::detail
