// Damage to snapshots, from the bytes up to the meaning of values.
#include "snapshot_corpus.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "h5_edit.hpp"

namespace orbita_fuzz {

namespace fs = std::filesystem;
using namespace h5edit;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string hex(unsigned v) {
  const char* d = "0123456789abcdef";
  return std::string("0x") + d[(v >> 4) & 15] + d[v & 15];
}

void flip(const fs::path& p, std::uintmax_t at, unsigned char mask, bool set) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  char c = 0;
  f.get(c);
  c = set ? static_cast<char>(mask) : static_cast<char>(c ^ mask);
  f.seekp(static_cast<std::streamoff>(at));
  f.put(c);
}

std::vector<hsize_t> with_rows(std::vector<hsize_t> d, hsize_t rows) {
  if (d.empty()) d.push_back(rows);
  d[0] = rows;
  return d;
}

hsize_t count(const std::vector<hsize_t>& d) {
  hsize_t n = 1;
  for (hsize_t x : d) n *= x;
  return n;
}

// One dataset given another shape or type (keeping its attributes).
Damage reshape(const Object& o, std::size_t variant) {
  const std::string& p = o.path;
  const hsize_t rows = o.dims.empty() ? 1 : o.dims[0];
  auto doubles = [](const std::vector<hsize_t>& d) { return std::vector<double>(count(d), 0.5); };
  auto shaped = [p, doubles](std::vector<hsize_t> d, std::string what) {
    return Damage{p + ": " + what, [p, d, doubles](const fs::path& f) {
                    const auto v = doubles(d);
                    replace_dataset(f, p, H5T_NATIVE_DOUBLE, d, v.data());
                  }};
  };
  switch (variant % 12) {
    case 0:
      return shaped(with_rows(o.dims, rows > 0 ? rows - 1 : 0), "one row fewer");
    case 1:
      return shaped(with_rows(o.dims, rows + 1), "one row more");
    case 2:
      return shaped(o.dims.size() > 1 ? std::vector<hsize_t>{rows} : std::vector<hsize_t>{rows, 3},
                    "rank changed (1-D <-> 2-D)");
    case 3:
      return shaped({rows, 2}, "two columns");
    case 4:
      return shaped({rows, 7}, "seven columns");
    case 5:
      return shaped({rows, 3, 2}, "rank 3");
    case 6:
      return shaped({}, "scalar dataspace");
    case 7:
      return shaped({rows, 0}, "zero columns");
    case 8:
      return {p + ": 2^40 rows (chunked, unwritten)", [p](const fs::path& f) {
                replace_dataset(f, p, H5T_NATIVE_DOUBLE, {hsize_t{1} << 40}, nullptr, true);
              }};
    case 9:
      return {p + ": int32 of the same shape", [p, o](const fs::path& f) {
                std::vector<int> v(count(o.dims), 7);
                replace_dataset(f, p, H5T_NATIVE_INT, o.dims, v.data());
              }};
    case 10:
      return {p + ": replaced by a string dataset",
              [p](const fs::path& f) { replace_with_strings(f, p); }};
    default:
      return {p + ": float32 of the same shape", [p, o](const fs::path& f) {
                std::vector<float> v(count(o.dims), 0.25f);
                replace_dataset(f, p, H5T_NATIVE_FLOAT, o.dims, v.data());
              }};
  }
}

// The values of a numeric dataset made unphysical.
Damage bad_values(const std::string& p, std::size_t variant) {
  struct V {
    const char* what;
    double value;
    bool all;
  };
  static const V kinds[] = {{"all NaN", kNan, true},    {"one NaN", kNan, false},
                            {"all -1", -1, true},       {"one negative", -0.5, false},
                            {"all zero", 0, true},      {"one +inf", kInf, false},
                            {"all 1e300", 1e300, true}, {"one -1e300", -1e300, false}};
  const V k = kinds[variant % std::size(kinds)];
  return {p + ": " + k.what, [p, k](const fs::path& f) {
            edit_values(f, p, [&](std::vector<double>& v) {
              if (v.empty()) throw std::runtime_error("empty");
              if (k.all)
                for (double& x : v) x = k.value;
              else
                v[v.size() / 2] = k.value;
            });
          }};
}

Damage bad_attribute(const Attribute& a, std::size_t variant) {
  const std::string o = a.object, n = a.name, label = a.object + " @" + a.name + ": ";
  switch (variant % 7) {
    case 0:
      return {label + "deleted", [o, n](const fs::path& f) { delete_attribute(f, o, n); }};
    case 1:
      if (a.is_string)
        return {label + "string -> number",
                [o, n](const fs::path& f) { attribute_doubles(f, o, n, {42}, true); }};
      return {label + "number -> string",
              [o, n](const fs::path& f) { attribute_string(f, o, n, "abc"); }};
    case 2:
      return {label + "NaN",
              [o, n](const fs::path& f) { attribute_doubles(f, o, n, {kNan}, true); }};
    case 3:
      return {label + "array of 2", [o, n](const fs::path& f) {
                attribute_doubles(f, o, n, {1, 2}, false);
              }};
    case 4:
      return {label + "null dataspace", [o, n](const fs::path& f) { attribute_null(f, o, n); }};
    case 5:
      return {label + "array of 5 strings",
              [o, n](const fs::path& f) { attribute_string(f, o, n, "xy", 5); }};
    default:
      return {label + "-1e300",
              [o, n](const fs::path& f) { attribute_doubles(f, o, n, {-1e300}, true); }};
  }
}

void add_specials(std::vector<Damage>& out, const Layout& l) {
  auto has = [&](const std::string& p) {
    for (const auto& o : l.objects)
      if (o.path == p) return true;
    return false;
  };
  const std::string params = "/Parameters";
  auto str_attr = [&](const std::string& obj, const std::string& name, const std::string& v,
                      const std::string& what) {
    out.push_back({obj + " @" + name + ": " + what,
                   [=](const fs::path& f) { attribute_string(f, obj, name, v); }});
  };
  auto num_attr = [&](const std::string& obj, const std::string& name, std::vector<double> v,
                      const std::string& what) {
    const bool scalar = v.size() == 1;
    out.push_back({obj + " @" + name + ": " + what,
                   [=](const fs::path& f) { attribute_doubles(f, obj, name, v, scalar); }});
  };
  str_attr(params, "resolved_scene_toml", "[[[ not toml", "garbage TOML");
  str_attr(params, "resolved_scene_toml", "", "empty");
  str_attr(params, "resolved_scene_toml", std::string(100000, '['), "100000 '['");
  str_attr(params, "sph.kernel", "\"bogus\"", "unknown kernel");
  str_attr(params, "sph.kernel", "42", "kernel as a number literal");
  str_attr(params, "setup.type", "\"nope\"", "unknown set-up");
  num_attr("/Header", "Dimension", {0}, "0");
  num_attr("/Header", "Dimension", {4}, "4");
  num_attr("/Header", "Dimension", {-1}, "-1");
  num_attr("/Header", "Dimension", {1e300}, "1e300");
  num_attr("/Header", "Step", {-1}, "-1");
  num_attr("/Header", "Step", {1e300}, "1e300");
  num_attr("/Header", "Step", {1, 2, 3}, "array of 3");
  num_attr("/Header", "Time", {kNan}, "NaN");
  num_attr("/Header", "Time", {-1e300}, "-1e300");
  num_attr("/Header", "BoxLo", {1, 1, 1}, "BoxLo above BoxHi");
  num_attr("/Header", "BoxHi", {kNan, kNan, kNan}, "NaN");
  num_attr("/Header", "Periodic", {5, 5}, "2 entries");
  num_attr("/Header", "BoxSize", {-1}, "negative");
  num_attr("/Units", "Unit length in cgs (U_L)", {0}, "zero");
  num_attr("/Units", "Unit time in cgs (U_t)", {kNan}, "NaN");
  out.push_back({"/Header: replaced by a dataset",
                 [](const fs::path& f) { replace_with_strings(f, "/Header"); }});
  for (const char* g : {"/PartType0", "/PartType5"}) {
    const std::string group = g;
    if (!has(group)) continue;
    out.push_back(
        {group + ": zero particles (every dataset 0 rows)", [group, l](const fs::path& f) {
           for (const auto& o : l.objects)
             if (!o.group && o.path.rfind(group + "/", 0) == 0 && o.numeric)
               replace_dataset(f, o.path, H5T_NATIVE_DOUBLE, with_rows(o.dims, 0), nullptr);
         }});
    out.push_back({group + "/loop: hard link to the root (a cycle)",
                   [group](const fs::path& f) { hard_link(f, group + "/loop", "/"); }});
    out.push_back({group + "/Masses: dangling soft link", [group](const fs::path& f) {
                     soft_link(f, group + "/Masses", "/nowhere/Masses");
                   }});
    out.push_back(
        {group + "/Coordinates: external link to a missing file", [group](const fs::path& f) {
           external_link(f, group + "/Coordinates", "missing.h5", "/x");
         }});
    out.push_back({group + "/ParticleIDs: all equal", [group](const fs::path& f) {
                     edit_values(f, group + "/ParticleIDs", [](std::vector<double>& v) {
                       for (double& x : v) x = 1;
                     });
                   }});
    out.push_back({group + "/ParticleIDs: 2^30 rows (8 GiB to read, past the memory bound)",
                   [group](const fs::path& f) {
                     replace_dataset(f, group + "/ParticleIDs", H5T_NATIVE_UINT64,
                                     {hsize_t{1} << 30}, nullptr, true);
                   }});
  }
  if (has("/Checkpoint")) {
    for (double v : {-1.0, 1e300, kNan})
      out.push_back({"/Checkpoint/orbita_step = " + std::to_string(v), [v](const fs::path& f) {
                       edit_values(f, "/Checkpoint/orbita_step", [v](std::vector<double>& x) {
                         for (double& y : x) y = v;
                       });
                     }});
    out.push_back({"/Checkpoint/orbita_step: empty", [](const fs::path& f) {
                     replace_dataset(f, "/Checkpoint/orbita_step", H5T_NATIVE_DOUBLE, {0}, nullptr);
                   }});
  }
}

}  // namespace

std::vector<Damage> byte_damages(std::uintmax_t size, int truncations, int flips, Rng& rng) {
  std::vector<Damage> out;
  std::vector<std::uintmax_t> cuts{0,  1,  4,  8,  9,  12,  16,  24,  32,   40,
                                   44, 48, 56, 64, 96, 128, 256, 512, 1024, 2048};
  for (int k = 1; static_cast<int>(cuts.size()) < truncations; ++k)
    cuts.push_back(size * static_cast<std::uintmax_t>(k) /
                       static_cast<std::uintmax_t>(truncations) +
                   rng.below(64));
  for (std::size_t i = 0; i < cuts.size() && static_cast<int>(i) < truncations; ++i) {
    const std::uintmax_t at = std::min(cuts[i], size - 1);
    out.push_back({"truncated to " + std::to_string(at) + " of " + std::to_string(size) + " bytes",
                   [at](const fs::path& f) { fs::resize_file(f, at); }});
  }
  for (int i = 0; i < flips; ++i) {
    const std::uintmax_t at =
        i % 2 == 0 ? rng.below(std::min<std::uintmax_t>(size, 4096)) : rng.below(size);
    const int how = static_cast<int>(rng.below(3));
    const unsigned char mask = how == 0   ? static_cast<unsigned char>(1u << rng.below(8))
                               : how == 1 ? 0xff
                                          : 0x00;
    const std::string what = how == 0 ? "bit flipped (^" + hex(mask) + ")" : "set to " + hex(mask);
    out.push_back({"byte " + std::to_string(at) + " " + what,
                   [at, mask, how](const fs::path& f) { flip(f, at, mask, how != 0); }});
  }
  return out;
}

std::vector<Damage> structural_damages(const fs::path& good, std::size_t limit, Rng& rng) {
  const Layout l = scan(good);
  std::vector<Damage> out;
  add_specials(out, l);
  const std::size_t specials = out.size();
  std::size_t variant = rng.below(12);
  for (const auto& o : l.objects) {
    if (o.path == "/") continue;
    out.push_back({o.path + ": deleted", [p = o.path](const fs::path& f) { unlink(f, p); }});
    if (o.group) continue;
    out.push_back(reshape(o, variant++));
    if (o.numeric && o.path.find("ParticleIDs") == std::string::npos)
      out.push_back(bad_values(o.path, variant++));
  }
  for (const auto& a : l.attributes) out.push_back(bad_attribute(a, variant++));
  // Every special case, and a spread over the rest up to `limit` in all.
  if (out.size() <= std::max(limit, specials)) return out;
  std::vector<Damage> chosen(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(specials));
  const std::size_t rest = std::max(limit, specials) - specials;
  const double stride = static_cast<double>(out.size() - specials) / static_cast<double>(rest);
  for (std::size_t k = 0; k < rest; ++k)
    chosen.push_back(out[specials + static_cast<std::size_t>(static_cast<double>(k) * stride)]);
  return chosen;
}

}  // namespace orbita_fuzz
