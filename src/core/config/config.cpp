// Config: loading, --set overrides, unknown-key detection and the resolved configuration.
#include "orbita/core/config.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "config_state.hpp"
#include "limits.hpp"

namespace orbita {

using detail::ConfigState;

namespace {

std::shared_ptr<ConfigState> parse_text(const std::string& text, const std::string& name) {
  detail::check_scene_limits(text, name);
  auto s = std::make_shared<ConfigState>();
  s->file = name;
  try {
    std::istringstream in(text);
    s->doc = toml::parse(in, name);
  } catch (const toml::syntax_error& e) {
    throw FileError(name + ":" + std::to_string(e.location().line()) + ": syntax error (line " +
                    std::to_string(e.location().line()) + "):\n" + e.what());
  } catch (const toml::exception& e) {
    throw FileError(name + ": cannot be read as TOML: " + e.what());
  }
  return s;
}

// Parses the right-hand side of a --set assignment as TOML; a bare word becomes a string.
toml::value parse_override_value(const std::string& value, const std::string& origin) {
  detail::check_scene_limits("v = " + value, origin);
  try {
    std::istringstream in("v = " + value);
    auto t = toml::parse(in, origin);
    return t.as_table().at("v");
  } catch (const toml::exception&) {
    std::string escaped;
    for (char c : value) {
      if (c == '"' || c == '\\') escaped += '\\';
      escaped += c;
    }
    std::istringstream in("v = \"" + escaped + "\"");
    auto t = toml::parse(in, origin);
    return t.as_table().at("v");
  }
}

bool is_table_array(const toml::value& v) {
  if (!v.is_array() || v.as_array().empty()) return false;
  for (const auto& e : v.as_array())
    if (!e.is_table()) return false;
  return true;
}

void collect_unknown(const ConfigState& s, const toml::value& tbl, const std::string& path,
                     std::vector<std::pair<std::string, const toml::value*>>& out) {
  for (const auto& [key, val] : tbl.as_table()) {
    const std::string full = detail::join_path(path, key);
    const std::string norm = detail::normalise_path(full);
    if (!s.known.count(norm)) {
      out.emplace_back(full, &val);
      continue;
    }
    if (val.is_table()) {
      collect_unknown(s, val, full, out);
    } else if (is_table_array(val)) {
      const auto& arr = val.as_array();
      for (std::size_t i = 0; i < arr.size(); ++i)
        collect_unknown(s, arr[i], full + "[" + std::to_string(i) + "]", out);
    }
  }
}

std::string unknown_message(const ConfigState& s, const std::string& full, const toml::value& val) {
  const std::string norm = detail::normalise_path(full);
  std::vector<std::string> candidates(s.known.begin(), s.known.end());
  std::string msg = "unknown key";
  auto best = closest_match(norm, candidates);
  if (!best) {
    // Same key name in another table (e.g. `dt` under [run] instead of [nbody]).
    const std::string leaf = norm.substr(norm.find_last_of('.') + 1);
    for (const auto& c : candidates)
      if (c.size() > leaf.size() && c.substr(c.size() - leaf.size()) == leaf &&
          c[c.size() - leaf.size() - 1] == '.')
        best = c;
  }
  if (best) msg += "; did you mean '" + *best + "'?";
  return s.where(val) + ": key '" + full + "': " + msg;
}

}  // namespace

Config Config::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot open scene file " + path.string());
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > detail::kMaxSceneBytes)
    throw FileError(path.string() + ": " + std::to_string(size) + " bytes; a scene file may hold " +
                    std::to_string(detail::kMaxSceneBytes));
  std::ostringstream text;
  text << in.rdbuf();
  return Config(parse_text(text.str(), path.string()));
}

Config Config::parse(const std::string& text, const std::string& name) {
  return Config(parse_text(text, name));
}

const std::string& Config::file_name() const {
  return state_->file;
}

Section Config::root() {
  return Section(state_, "");
}

void Config::set(std::string_view assignment) {
  const std::string origin = "--set " + std::string(assignment);
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw ConfigError(origin, std::string(assignment), "expected key=value");
  std::string key(assignment.substr(0, eq));
  while (!key.empty() && key.back() == ' ') key.pop_back();
  const std::string value(assignment.substr(eq + 1));
  std::vector<std::string> parts;
  {
    std::string cur;
    for (char c : key) {
      if (c == '.') {
        parts.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    parts.push_back(cur);
  }
  for (const auto& p : parts)
    if (p.empty()) throw ConfigError(origin, key, "empty component in dotted key");

  // "key=" (nothing after '=') removes the key: the scene then reads its default, or does not
  // have the key at all (e.g. a key that only one integrator accepts, when another is chosen).
  // An empty string value is written as key="".
  const bool remove = value.find_first_not_of(' ') == std::string::npos;
  toml::value* cur = &state_->doc;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const auto& p = parts[i];
    if (remove && cur->is_table() && !cur->as_table().count(p)) return;  // nothing to remove
    if (cur->is_array()) {
      const bool digits = p.find_first_not_of("0123456789") == std::string::npos;
      if (!digits || std::stoul(p) >= cur->as_array().size())
        throw ConfigError(origin, key,
                          "'" + p + "' is not an index of the array (size " +
                              std::to_string(cur->as_array().size()) + ")");
      cur = &cur->as_array()[std::stoul(p)];
    } else if (cur->is_table()) {
      auto& tbl = cur->as_table();
      if (!tbl.count(p)) tbl[p] = toml::table{};
      cur = &tbl[p];
    } else {
      throw ConfigError(origin, key, "'" + p + "' is a value, not a table");
    }
  }
  if (!cur->is_table()) throw ConfigError(origin, key, "parent is not a table");
  if (remove) {
    cur->as_table().erase(parts.back());
    return;
  }
  cur->as_table()[parts.back()] = parse_override_value(value, origin);
}

std::vector<std::string> Config::unknown_keys() const {
  std::vector<std::pair<std::string, const toml::value*>> found;
  collect_unknown(*state_, state_->doc, "", found);
  std::vector<std::string> msgs;
  for (const auto& [path, val] : found) msgs.push_back(unknown_message(*state_, path, *val));
  return msgs;
}

bool Config::has_problems() const {
  return !state_->problems.empty();
}

void Config::add_problem(const ConfigError& e) {
  state_->report(e.where(), e.key(), e.message());
}

void Config::finish(bool complete) const {
  std::vector<ConfigError> all = state_->problems;
  std::vector<std::pair<std::string, const toml::value*>> found;
  collect_unknown(*state_, state_->doc, "", found);
  bool left_out = false;
  for (const auto& [path, val] : found) {
    if (state_->problem_keys.count(path)) continue;
    const std::string msg = unknown_message(*state_, path, *val);
    // After an early stop a key that was never asked for may still be a valid one.
    if (!complete && msg.find("did you mean") == std::string::npos) {
      left_out = true;
      continue;
    }
    all.emplace_back(state_->where(*val), path, msg.substr(msg.find("': ") + 3));
  }
  if (all.empty()) return;
  std::string note;
  if (!complete)
    note = left_out ? "reading stopped at the first problem that it could not pass; keys after it "
                      "were not checked"
                    : "reading stopped at the first problem that it could not pass";
  throw ConfigErrors(state_->file, std::move(all), note);
}

std::vector<std::pair<std::string, std::string>> Config::resolved_flat() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& p : state_->order) out.emplace_back(p, toml::format(state_->resolved.at(p)));
  return out;
}

std::string Config::resolved_toml() const {
  // Group keys by the table that holds them, tables in the order they were first read.
  std::vector<std::string> tables;
  std::map<std::string, std::vector<std::string>> keys;
  for (const auto& p : state_->order) {
    const auto dot = p.find_last_of('.');
    const std::string table = dot == std::string::npos ? "" : p.substr(0, dot);
    if (!keys.count(table)) tables.push_back(table);
    keys[table].push_back(p);
  }
  std::stable_partition(tables.begin(), tables.end(),
                        [](const std::string& t) { return t.empty(); });
  std::ostringstream out;
  out << "# Resolved configuration (defaults filled in, overrides applied)\n";
  for (const auto& t : tables) {
    if (!t.empty()) {
      const auto br = t.find('[');
      if (br != std::string::npos && t.back() == ']' && t.find('.', br) == std::string::npos)
        out << "\n[[" << t.substr(0, br) << "]]\n";
      else
        out << "\n[" << t << "]\n";
    }
    for (const auto& k : keys[t]) {
      const auto dot = k.find_last_of('.');
      const std::string leaf = dot == std::string::npos ? k : k.substr(dot + 1);
      out << leaf << " = " << toml::format(state_->resolved.at(k)) << "\n";
    }
  }
  return out.str();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance: a transposition counts as one edit.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 4);
  std::optional<std::string> best;
  std::size_t best_d = limit + 1;
  if (word.size() > 256) return best;  // no key is that long: not a typo of one
  for (const auto& c : candidates) {
    // The distance is at least the difference in length: skip the O(n m) table when it is over.
    if (c.size() + limit < word.size() || word.size() + limit < c.size()) continue;
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace orbita
