#include "orbita/compare/variants.hpp"

#include "orbita/core/errors.hpp"

namespace orbita::compare {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// Splits at commas outside brackets and quotes.
std::vector<std::string> split_values(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : s) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(trim(cur));
  return out;
}

// The variants of the given assignment lists, the first the reference of the others.
std::vector<Variant> variants_of(std::vector<std::vector<Assignment>> combos,
                                 const std::vector<Axis>& axes) {
  std::vector<Variant> out;
  for (auto& c : combos) {
    Variant v;
    v.shown = c;
    v.assignments = c;
    v.name = directory_name(c);
    if (!out.empty()) v.reference = out.front().name;
    if (axes.size() == 1) v.key = axes.front().key;
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace

Axis parse_vary(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos)
    throw InputError("--vary " + arg + ": expected key=value1,value2,...");
  Axis a;
  a.key = trim(arg.substr(0, eq));
  if (a.key.empty()) throw InputError("--vary " + arg + ": empty key");
  for (auto& v : split_values(arg.substr(eq + 1))) {
    if (v.empty()) throw InputError("--vary " + arg + ": empty value");
    a.values.push_back(v);
  }
  return a;
}

std::vector<Variant> product(const std::vector<Axis>& axes) {
  std::vector<std::vector<Assignment>> combos{{}};
  for (const Axis& a : axes) {
    std::vector<std::vector<Assignment>> next;
    for (const auto& c : combos)
      for (const auto& v : a.values) {
        auto d = c;
        d.push_back({a.key, v});
        next.push_back(std::move(d));
      }
    combos = std::move(next);
  }
  return variants_of(std::move(combos), axes);
}

std::vector<Variant> listed(const std::vector<Axis>& axes) {
  if (axes.empty()) return variants_of({{}}, axes);
  const std::size_t n = axes.front().values.size();
  for (const Axis& a : axes)
    if (a.values.size() != n)
      throw InputError("--zip: every --vary needs as many values as the first (" +
                       axes.front().key + " has " + std::to_string(n) + ", " + a.key + " has " +
                       std::to_string(a.values.size()) + ")");
  std::vector<std::vector<Assignment>> combos(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const Axis& a : axes) combos[i].push_back({a.key, a.values[i]});
  return variants_of(std::move(combos), axes);
}

std::string directory_name(const std::vector<Assignment>& shown) {
  if (shown.empty()) return "base";
  std::string name;
  for (const auto& a : shown) {
    if (!name.empty()) name += ',';
    name += a.key + "=" + a.value;
  }
  for (char& c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-' || c == '+' || c == '=' || c == ',';
    if (!ok) c = '_';
  }
  if (name.front() == '.') name.front() = '_';  // no hidden directory, no ".."
  return name;
}

std::vector<std::string> overrides(const Variant& v, const std::vector<std::string>& user_sets) {
  std::vector<std::string> out = user_sets;
  for (const auto& a : v.assignments) out.push_back(a.key + "=" + a.value);
  return out;
}

}  // namespace orbita::compare
