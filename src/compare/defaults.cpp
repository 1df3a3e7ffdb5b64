#include "orbita/compare/defaults.hpp"

#include <algorithm>

namespace orbita::compare {

namespace {

struct Choice {
  const char* key;
  std::vector<const char*> values;
};

std::vector<Variant> gas_variants(const Resolved& base) {
  static const std::vector<Choice> choices = {
      {"integrator.type", {"euler", "leapfrog"}},
      {"sph.force", {"lecture", "symmetric"}},
      {"sph.h_mode", {"global", "evolved", "adaptive"}},
      {"sph.kernel", {"gaussian", "cubic", "wendland_c4"}},
  };
  std::vector<Variant> out(1);
  out[0].name = "base";
  out[0].base = true;
  for (const auto& c : choices) {
    const std::string have = plain_value(base, c.key);
    for (const char* v : c.values) {
      if (have == v) continue;
      Variant x;
      x.shown = {{c.key, v}};
      x.assignments = x.shown;
      x.name = directory_name(x.shown);
      x.reference = "base";
      x.key = c.key;
      out.push_back(std::move(x));
    }
  }
  return out;
}

// One N-body configuration of the default set: what it shows and every key it needs.
struct NbodySpec {
  const char* id;
  std::vector<Assignment> shown, needs;
  bool matches(const std::string& integ, const std::string& coords, const std::string& corr) const {
    std::string i, c, k = "0";
    for (const auto& a : shown) {
      if (a.key == "nbody.integrator") i = a.value;
      if (a.key == "nbody.coordinates") c = a.value;
      if (a.key == "nbody.corrector") k = a.value;
    }
    if (i != integ) return false;
    if (i == "hybrid" || i == "ias15") return true;
    return c == coords && k == corr;
  }
};

std::vector<Variant> nbody_variants(const Resolved& base) {
  const std::string integ = plain_value(base, "nbody.integrator");
  const std::string coords = plain_value(base, "nbody.coordinates");
  std::string corr = plain_value(base, "nbody.corrector");
  if (corr.empty()) corr = "0";
  // Keys only some integrators read: removed where they would be refused as unknown.
  const Assignment no_hill{"nbody.encounter_hill_radii", ""}, no_eps{"nbody.epsilon", ""},
      no_corr{"nbody.corrector", ""}, no_split{"nbody.splitting", ""}, no_kern{"nbody.kernel", ""};
  const std::vector<NbodySpec> specs = {
      {"hybrid",
       {{"nbody.integrator", "hybrid"}},
       {{"nbody.coordinates", "democratic_heliocentric"}, no_corr, no_split, no_kern}},
      {"wh_dh",
       {{"nbody.integrator", "wh"}, {"nbody.coordinates", "democratic_heliocentric"}},
       {no_hill, no_eps, no_corr, no_split, no_kern}},
      {"wh_j",
       {{"nbody.integrator", "wh"}, {"nbody.coordinates", "jacobi"}},
       {no_hill, no_eps, no_corr}},
      {"wh_j11",
       {{"nbody.integrator", "wh"}, {"nbody.coordinates", "jacobi"}, {"nbody.corrector", "11"}},
       {no_hill, no_eps}},
      {"ias15", {{"nbody.integrator", "ias15"}}, {no_hill, no_corr, no_split, no_kern}},
  };
  // Which row each configuration is compared with, and the key of that comparison.
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> pairs = {
      {"wh_dh", {"hybrid", "nbody.integrator"}},
      {"wh_j", {"wh_dh", "nbody.coordinates"}},
      {"wh_j11", {"wh_j", "nbody.corrector"}},
      {"ias15", {"wh_j", "nbody.integrator=ias15"}},
  };
  std::vector<Variant> out;
  std::vector<std::string> ids;
  Variant b;
  b.name = "base";
  b.base = true;
  out.push_back(b);
  ids.push_back("");
  for (const auto& s : specs) {
    if (s.matches(integ, coords, corr)) {
      ids[0] = s.id;
      continue;
    }
    Variant v;
    // Named after the shown values the base does not already have.
    for (const auto& a : s.shown) {
      std::string have = plain_value(base, a.key);
      if (a.key == "nbody.corrector" && have.empty()) have = "0";
      if (have != a.value) v.shown.push_back(a);
    }
    v.assignments = s.shown;
    v.assignments.insert(v.assignments.end(), s.needs.begin(), s.needs.end());
    v.name = directory_name(v.shown);
    out.push_back(std::move(v));
    ids.push_back(s.id);
  }
  auto name_of = [&](const std::string& id) -> std::string {
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (ids[i] == id) return out[i].name;
    return {};
  };
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (const auto& [id, ref] : pairs)
      if (ids[i] == id) {
        out[i].reference = name_of(ref.first);
        out[i].key = ref.second;
      }
    // The hybrid as a variant (a WH or IAS15 base scene) is compared with the base.
    if (ids[i] == "hybrid" && !out[i].base) {
      out[i].reference = "base";
      out[i].key = "nbody.integrator";
    }
    if (!out[i].base && out[i].reference.empty()) out[i].reference = "base";
  }
  return out;
}

}  // namespace

std::string plain_value(const Resolved& r, const std::string& key) {
  for (const auto& [k, v] : r)
    if (k == key) {
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return v.substr(1, v.size() - 2);
      return v;
    }
  return {};
}

SceneKind scene_kind(const Resolved& base) {
  const bool gas = std::any_of(base.begin(), base.end(),
                               [](const auto& kv) { return kv.first.rfind("sph.", 0) == 0; });
  return gas ? SceneKind::gas : SceneKind::nbody;
}

std::vector<Variant> default_variants(SceneKind kind, const Resolved& base) {
  return kind == SceneKind::gas ? gas_variants(base) : nbody_variants(base);
}

}  // namespace orbita::compare
