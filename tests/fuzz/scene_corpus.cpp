// Scene mutations, on the text line by line: what a hand edit, a bad merge or a corrupted file
// can do to a TOML scene.
#include "scene_corpus.hpp"

#include <functional>
#include <map>
#include <regex>

namespace orbita_fuzz {

namespace {

struct Line {
  enum Kind { other, table, array_table, keyval } kind = other;
  std::string text;
  std::size_t value_begin = 0, value_end = 0;  // of keyval lines
  std::string value() const { return text.substr(value_begin, value_end - value_begin); }
};

std::vector<Line> split(const std::string& text) {
  std::vector<Line> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    Line l;
    l.text = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    const std::size_t first = l.text.find_first_not_of(" \t");
    if (first != std::string::npos && l.text[first] == '[') {
      l.kind = l.text.compare(first, 2, "[[") == 0 ? Line::array_table : Line::table;
    } else if (first != std::string::npos && l.text[first] != '#') {
      const std::size_t eq = l.text.find('=');
      if (eq != std::string::npos) {
        l.kind = Line::keyval;
        l.value_begin = l.text.find_first_not_of(" \t", eq + 1);
        if (l.value_begin == std::string::npos) l.value_begin = l.text.size();
        // The value ends at a comment outside a string.
        bool in_string = false;
        l.value_end = l.text.size();
        for (std::size_t i = l.value_begin; i < l.text.size(); ++i) {
          if (l.text[i] == '"') in_string = !in_string;
          if (l.text[i] == '#' && !in_string) {
            l.value_end = i;
            break;
          }
        }
        while (l.value_end > l.value_begin &&
               std::isspace(static_cast<unsigned char>(l.text[l.value_end - 1])))
          --l.value_end;
      }
    }
    out.push_back(l);
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  return out;
}

std::string join(const std::vector<Line>& lines) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i)
    out += lines[i].text + (i + 1 < lines.size() ? "\n" : "");
  return out;
}

std::vector<std::size_t> indices_of(const std::vector<Line>& lines, Line::Kind k) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].kind == k) out.push_back(i);
  return out;
}

bool is_number(const std::string& v) {
  static const std::regex num(R"([+-]?(\d[\d_]*)?(\.\d+)?([eE][+-]?\d+)?)");
  return !v.empty() && std::regex_match(v, num) &&
         std::isdigit(static_cast<unsigned char>(v.back()));
}

// Replaces the value of one key = value line (chosen by `rng`, preferring `prefer` when the scene
// has that key) with `make(old value)`.
Mutant replace_value(const std::string& base, Rng& rng, const std::string& what,
                     const std::function<std::string(const std::string&)>& make,
                     const std::string& prefer = {}) {
  auto lines = split(base);
  auto kv = indices_of(lines, Line::keyval);
  std::size_t i = rng.pick(kv);
  if (!prefer.empty() && rng.chance(40))
    for (std::size_t k : kv)
      if (lines[k].text.find(prefer) != std::string::npos) i = k;
  Line& l = lines[i];
  const std::string old = l.value();
  const std::string now = make(old);
  l.text = l.text.substr(0, l.value_begin) + now + l.text.substr(l.value_end);
  const std::string shown =
      now.size() > 60 ? now.substr(0, 60) + "...(" + std::to_string(now.size()) + " chars)" : now;
  return {
      join(lines), what + ": line " + std::to_string(i + 1) + " value " + old + " -> " + shown, {}};
}

std::string nested(const std::string& open, const std::string& inner, const std::string& close,
                   std::size_t depth) {
  std::string s;
  s.reserve(depth * (open.size() + close.size()) + inner.size());
  for (std::size_t i = 0; i < depth; ++i) s += open;
  s += inner;
  for (std::size_t i = 0; i < depth; ++i) s += close;
  return s;
}

Mutant delete_line(const std::string& base, Rng& rng) {
  auto lines = split(base);
  std::size_t i = rng.below(lines.size());
  for (int tries = 0; tries < 20 && lines[i].kind == Line::other; ++tries)
    i = rng.below(lines.size());
  const std::string gone = lines[i].text;
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
  return {join(lines), "delete line " + std::to_string(i + 1) + ": " + gone, {}};
}

Mutant swap_values(const std::string& base, Rng& rng) {
  auto lines = split(base);
  auto kv = indices_of(lines, Line::keyval);
  const std::size_t a = rng.pick(kv), b = rng.pick(kv);
  const std::string va = lines[a].value(), vb = lines[b].value();
  Line& la = lines[a];
  la.text = la.text.substr(0, la.value_begin) + vb + la.text.substr(la.value_end);
  lines[b] = split(join(lines))[b];  // positions of b are unchanged unless a == b
  Line& lb = lines[b];
  if (a != b) lb.text = lb.text.substr(0, lb.value_begin) + va + lb.text.substr(lb.value_end);
  return {join(lines),
          "swap values of lines " + std::to_string(a + 1) + " and " + std::to_string(b + 1),
          {}};
}

Mutant duplicate(const std::string& base, Rng& rng) {
  auto lines = split(base);
  auto tables = indices_of(lines, Line::table);
  auto arrays = indices_of(lines, Line::array_table);
  tables.insert(tables.end(), arrays.begin(), arrays.end());
  if (tables.empty() || rng.chance(30)) {
    auto kv = indices_of(lines, Line::keyval);
    const std::size_t i = rng.pick(kv);
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i) + 1, lines[i]);
    return {join(lines), "duplicate key line " + std::to_string(i + 1), {}};
  }
  const std::size_t t = rng.pick(tables);
  std::size_t end = t + 1;
  while (end < lines.size() && lines[end].kind != Line::table &&
         lines[end].kind != Line::array_table)
    ++end;
  std::string block;
  for (std::size_t i = t; i < end; ++i) block += lines[i].text + "\n";
  return {base + "\n" + block, "duplicate table " + lines[t].text + " at the end", {}};
}

Mutant remove_table(const std::string& base, Rng& rng) {
  auto lines = split(base);
  auto tables = indices_of(lines, Line::table);
  auto arrays = indices_of(lines, Line::array_table);
  tables.insert(tables.end(), arrays.begin(), arrays.end());
  const std::size_t t = rng.pick(tables);
  std::size_t end = t + 1;
  while (end < lines.size() && lines[end].kind != Line::table &&
         lines[end].kind != Line::array_table)
    ++end;
  const std::string what = "remove table " + lines[t].text + " and its keys";
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(t),
              lines.begin() + static_cast<std::ptrdiff_t>(end));
  return {join(lines), what, {}};
}

Mutant random_bytes(const std::string& base, Rng& rng) {
  std::string s = base;
  const std::size_t n = 1 + rng.below(64);
  const std::size_t at = rng.below(s.size() + 1);
  std::string bytes;
  for (std::size_t i = 0; i < n; ++i) bytes += static_cast<char>(rng.below(256));
  if (rng.chance(50)) {
    s.insert(at, bytes);
    return {s, std::to_string(n) + " random bytes inserted at offset " + std::to_string(at), {}};
  }
  s.replace(at, std::min(n, s.size() - at), bytes);
  return {s, std::to_string(n) + " bytes overwritten at offset " + std::to_string(at), {}};
}

Mutant truncate(const std::string& base, Rng& rng) {
  const std::size_t at = rng.below(base.size());
  return {base.substr(0, at), "truncated at byte " + std::to_string(at), {}};
}

Mutant deep_nesting(const std::string& base, Rng& rng) {
  const std::size_t depth = rng.pick(std::vector<std::size_t>{1000, 10000, 10000, 100000});
  const std::string d = std::to_string(depth);
  switch (rng.below(6)) {
    case 0:
      return replace_value(base, rng, d + " nested arrays",
                           [&](const std::string&) { return nested("[", "1", "]", depth); });
    case 1:
      return replace_value(base, rng, d + " nested inline tables",
                           [&](const std::string&) { return nested("{a=", "1", "}", depth); });
    case 2:
      return replace_value(base, rng, d + " unclosed arrays",
                           [&](const std::string&) { return nested("[", "", "", depth); });
    case 3:
      return {base + "\n" + nested("a.", "a = 1", "", depth) + "\n", d + "-part dotted key", {}};
    case 4:
      return {
          base + "\n[" + nested("t.", "t", "", depth) + "]\nx = 1\n", d + "-part table header", {}};
    default:
      return replace_value(base, rng, d + " nested arrays of inline tables",
                           [&](const std::string&) { return nested("[{a=", "1", "}]", depth); });
  }
}

Mutant long_string(const std::string& base, Rng& rng) {
  const std::string big(1 << 20, 'x');
  switch (rng.below(5)) {
    case 0:
      return replace_value(base, rng, "1 MB string value",
                           [&](const std::string&) { return "\"" + big + "\""; });
    case 1:
      return {base + "\n" + big + " = 1\n", "1 MB key", {}};
    case 2:
      return {base + "\n[" + big + "]\n", "1 MB table name", {}};
    case 3:
      return replace_value(base, rng, "1 MB number",
                           [&](const std::string&) { return "1" + std::string(1 << 20, '0'); });
    default:
      return replace_value(base, rng, "1 MB multi-line string",
                           [&](const std::string&) { return "'''" + big + "\n" + big + "'''"; });
  }
}

const std::vector<std::string> kHuge{"1e300",
                                     "-1e300",
                                     "1.7976931348623157e308",
                                     "9223372036854775807",
                                     "-9223372036854775808",
                                     "4294967296",
                                     "2147483648",
                                     "1e18",
                                     "18446744073709551616",
                                     "1e999",
                                     "5e-324",
                                     "1e-300",
                                     "1000000000"};
const std::vector<std::string> kTypes{
    "\"text\"",       "[1, 2, 3]", "true",       "{ a = 1 }", "1979-05-27T07:32:00Z", "3", "2.5",
    "[\"a\", \"b\"]", "''",        "[[1], [2]]", "07:32:00"};
const std::vector<std::string> kNan{"nan",  "+nan", "-nan",        "inf",
                                    "-inf", "+inf", "[nan, 0, 0]", "[inf, -inf, nan]"};
const std::vector<std::string> kCounts{"0",
                                       "1",
                                       "2",
                                       "3",
                                       "7",
                                       "-1",
                                       "3000",
                                       "1000000000",
                                       "2147483648",
                                       "4294967297",
                                       "9223372036854775807",
                                       "12345",
                                       "1e6",
                                       "\"300\""};
const std::vector<std::string> kSets{"run.max_steps=-1",
                                     "setup.n_particles=0",
                                     "run.t_end=nan",
                                     "garbage",
                                     "=1",
                                     "a.b.c.d=1",
                                     "sph.kernel=[1]",
                                     "run.t_end=",
                                     "run=1",
                                     "setup.n_particles=99999999999999999999",
                                     "nbody.dt=0",
                                     "[run]=3",
                                     "run.t_end=\"abc\"",
                                     "output.snapshot_every=0",
                                     "run.t_end=-1",
                                     "output.snapshot_every=1e-300",
                                     "run.t_end=1e300",
                                     "setup=[]",
                                     "bodies=1",
                                     "bodies.0.mass=-1",
                                     "units.system=\"x\"",
                                     "output.timeseries_every=0",
                                     "setup.type=\"nope\"",
                                     "gravity.theta=nan",
                                     "nbody.dt=-0.1",
                                     "sph.eta=1e300",
                                     "eos.gamma=1",
                                     "integrator.courant=0"};

using MutationFn = std::function<Mutant(const std::string&, Rng&)>;

std::vector<std::pair<std::string, MutationFn>> mutations() {
  return {
      {"delete line", delete_line},
      {"swap values", swap_values},
      {"type change",
       [](const std::string& b, Rng& r) {
         return replace_value(b, r, "type change",
                              [&](const std::string&) { return r.pick(kTypes); });
       }},
      {"huge number",
       [](const std::string& b, Rng& r) {
         return replace_value(
             b, r, "huge number", [&](const std::string&) { return r.pick(kHuge); }, "n_particles");
       }},
      {"negative number",
       [](const std::string& b, Rng& r) {
         return replace_value(b, r, "negative", [&](const std::string& v) {
           if (is_number(v)) return v[0] == '-' ? v.substr(1) : "-" + v;
           return std::string(r.chance(50) ? "-1" : "-1e-300");
         });
       }},
      {"nan or inf",
       [](const std::string& b, Rng& r) {
         return replace_value(b, r, "nan/inf", [&](const std::string&) { return r.pick(kNan); });
       }},
      {"empty array",
       [](const std::string& b, Rng& r) {
         return replace_value(b, r, "empty array", [&](const std::string&) {
           return r.pick(std::vector<std::string>{"[]", "[[]]", "{}", "[ ]"});
         });
       }},
      {"wrong array length",
       [](const std::string& b, Rng& r) {
         return replace_value(
             b, r, "wrong array length",
             [&](const std::string& v) {
               if (!v.empty() && v[0] == '[') {
                 const std::size_t comma = v.rfind(',');
                 if (comma != std::string::npos && r.chance(50)) return v.substr(0, comma) + "]";
                 return v.substr(0, v.size() - 1) + ", 1.0, 2.0]";
               }
               return r.pick(
                   std::vector<std::string>{"[1.0, 2.0]", "[1.0]", "[1.0, 2.0, 3.0, 4.0]"});
             },
             "position");
       }},
      {"duplicate", duplicate},
      {"random bytes", random_bytes},
      {"deep nesting", deep_nesting},
      {"long string", long_string},
      {"truncate", truncate},
      {"bad --set",
       [](const std::string& b, Rng& r) {
         const std::string s = r.pick(kSets);
         return Mutant{b, "--set " + s, {"--set", s}};
       }},
      {"zero",
       [](const std::string& b, Rng& r) {
         return replace_value(b, r, "zero", [&](const std::string& v) {
           return std::string(v.find('.') != std::string::npos ? "0.0" : "0");
         });
       }},
      {"remove table", remove_table},
      {"particle count",
       [](const std::string& b, Rng& r) {
         if (b.find("n_particles") == std::string::npos) return swap_values(b, r);
         return replace_value(
             b, r, "particle count", [&](const std::string&) { return r.pick(kCounts); },
             "n_particles");
       }},
  };
}

}  // namespace

std::string small_base(const std::string& scene_name, const std::string& text) {
  static const std::map<std::string, int> kSmall{{"cloud_collapse", 300},
                                                 {"disc", 300},
                                                 {"disc_two_planets", 300},
                                                 {"evrard_collapse", 300},
                                                 {"gresho", 256},
                                                 {"kelvin_helmholtz", 256},
                                                 {"sedov", 512},
                                                 {"sod", 500},
                                                 {"toy_star", 100},
                                                 {"hernquist_sphere", 500},
                                                 {"disc_galaxy", 600},
                                                 {"galaxy_merger", 1200}};
  const auto it = kSmall.find(scene_name);
  if (it == kSmall.end()) return text;
  auto lines = split(text);
  static const std::regex n_line(R"(\s*n_particles\s*=\s*\d+\s*(#.*)?)");
  // The glass of the Evrard sphere takes seconds to relax even at 300 particles (tests/sph
  // covers it); the corpus starts from the cubic lattice.
  static const std::regex glass(R"(\s*lattice\s*=\s*"glass".*)");
  // A galaxy's step is a block of individual steps up to the next output: short outputs keep
  // its three steps short even when a mutant drops n_particles (10,000 and more by default).
  static const std::regex every_line(R"(\s*snapshot_every\s*=.*)");
  const bool galaxy =
      scene_name.find("galaxy") != std::string::npos || scene_name == "hernquist_sphere";
  for (auto& l : lines) {
    if (std::regex_match(l.text, n_line)) l.text = "n_particles = " + std::to_string(it->second);
    if (std::regex_match(l.text, glass)) l.text = "lattice = \"cubic\"";
    if (galaxy && std::regex_match(l.text, every_line)) l.text = "snapshot_every = 0.05";
  }
  return join(lines);
}

Mutant mutate_scene(const std::string& base, int index, Rng& rng) {
  static const auto all = mutations();
  const auto& [name, fn] = all[static_cast<std::size_t>(index) % all.size()];
  Mutant m = fn(base, rng);
  m.what = name + ": " + m.what;
  return m;
}

}  // namespace orbita_fuzz
