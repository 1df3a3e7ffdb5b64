#include "config_state.hpp"

#include <cctype>

namespace orbita::detail {

std::string normalise_path(const std::string& path) {
  std::string out;
  out.reserve(path.size());
  bool in_index = false;
  for (char c : path) {
    if (c == '[') {
      in_index = true;
      out += '[';
      continue;
    }
    if (c == ']') {
      in_index = false;
      out += ']';
      continue;
    }
    if (!in_index) out += c;
  }
  return out;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : path) {
    if (c == '.') {
      if (!cur.empty()) parts.push_back(cur);
      cur.clear();
    } else if (c == '[') {
      if (!cur.empty()) parts.push_back(cur);
      cur.assign(1, '[');  // (not cur = "[": gcc 12 -Wrestrict false positive)
    } else if (c == ']') {
      cur += ']';
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) parts.push_back(cur);
  return parts;
}

std::string join_path(const std::string& parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  return parent + "." + std::string(key);
}

const toml::value* ConfigState::find(const std::string& path) const {
  const toml::value* cur = &doc;
  for (const auto& part : split_path(path)) {
    if (part.front() == '[') {
      if (!cur->is_array()) return nullptr;
      const std::size_t i = std::stoul(part.substr(1, part.size() - 2));
      const auto& arr = cur->as_array();
      if (i >= arr.size()) return nullptr;
      cur = &arr[i];
    } else {
      if (!cur->is_table()) return nullptr;
      const auto& tbl = cur->as_table();
      auto it = tbl.find(part);
      if (it == tbl.end()) return nullptr;
      cur = &it->second;
    }
  }
  return cur;
}

void ConfigState::mark_known(const std::string& path) {
  // A key is known, and so is every table on its way.
  std::string norm = normalise_path(path);
  known.insert(norm);
  for (std::size_t p = norm.find_last_of(".["); p != std::string::npos && p > 0;
       p = norm.find_last_of(".[", p - 1)) {
    known.insert(norm.substr(0, p));
  }
}

void ConfigState::record(const std::string& path, const toml::value& v) {
  mark_known(path);
  if (resolved.find(path) == resolved.end()) order.push_back(path);
  resolved[path] = v;
}

void ConfigState::report(std::string where, std::string key, const std::string& message) {
  if (!problem_keys.insert(key).second) return;
  problems.emplace_back(std::move(where), std::move(key), message);
}

std::string ConfigState::where(const toml::value& v) const {
  const auto loc = v.location();
  const std::string& name = loc.file_name();
  if (name.rfind("--set", 0) == 0) return name;
  if (name.empty() || name == "unknown file") return file;
  return name + ":" + std::to_string(loc.line());
}

}  // namespace orbita::detail
