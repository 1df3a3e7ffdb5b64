#include "orbita/maps/galaxy_centre.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace orbita::maps {
namespace {

struct Points {
  std::vector<std::array<double, 3>> x;
  std::vector<double> m, phi;
};

Points points_of(const io::ParticleGroup& g) {
  Points p;
  const io::Dataset* c = g.find("Coordinates");
  if (g.count == 0 || !c || c->components != 3 || c->values.size() != 3 * g.count) return p;
  const io::Dataset* m = g.find("Masses");
  const io::Dataset* phi = g.find("Potentials");
  p.x.resize(g.count);
  p.m.assign(g.count, 1.0);
  for (std::size_t i = 0; i < g.count; ++i) {
    p.x[i] = {c->values[3 * i], c->values[3 * i + 1], c->values[3 * i + 2]};
    if (m && m->values.size() == g.count) p.m[i] = m->values[i];
  }
  if (phi && phi->values.size() == g.count &&
      std::any_of(phi->values.begin(), phi->values.end(), [](double v) { return v != 0; }))
    p.phi = phi->values;
  return p;
}

std::array<double, 3> mean_of(const Points& p, const std::vector<std::size_t>& idx) {
  std::array<double, 3> s{0, 0, 0};
  double ms = 0;
  for (std::size_t i : idx) {
    for (int d = 0; d < 3; ++d) s[d] += p.m[i] * p.x[i][d];
    ms += p.m[i];
  }
  if (ms > 0)
    for (double& v : s) v /= ms;
  return s;
}

std::array<double, 3> most_bound(const Points& p) {
  std::vector<std::size_t> idx(p.x.size());
  std::iota(idx.begin(), idx.end(), std::size_t(0));
  const std::size_t k = std::min<std::size_t>(32, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + std::ptrdiff_t(k), idx.end(),
                    [&](std::size_t a, std::size_t b) { return p.phi[a] < p.phi[b]; });
  idx.resize(k);
  return mean_of(p, idx);
}

std::array<double, 3> shrinking_spheres(const Points& p) {
  std::vector<std::size_t> idx(p.x.size());
  std::iota(idx.begin(), idx.end(), std::size_t(0));
  std::array<double, 3> c = mean_of(p, idx);
  auto d2 = [&](std::size_t i) {
    double s = 0;
    for (int d = 0; d < 3; ++d) s += (p.x[i][d] - c[d]) * (p.x[i][d] - c[d]);
    return s;
  };
  double r2 = 0;
  for (std::size_t i : idx) r2 = std::max(r2, d2(i));
  const std::size_t stop =
      std::max<std::size_t>(std::min<std::size_t>(1000, idx.size()), idx.size() / 100);
  while (idx.size() > stop) {
    r2 *= 0.975 * 0.975;
    std::vector<std::size_t> in;
    for (std::size_t i : idx)
      if (d2(i) <= r2) in.push_back(i);
    if (in.size() < stop) break;
    idx.swap(in);
    c = mean_of(p, idx);
  }
  return c;
}

}  // namespace

const char* component_name(Component c) {
  return c == Component::gas ? "gas" : c == Component::stars ? "stars" : "dark_matter";
}
const char* component_title(Component c) {
  return c == Component::gas ? "Gas" : c == Component::stars ? "Stars" : "Dark matter";
}
const io::ParticleGroup& component_group(const io::Snapshot& s, Component c) {
  return c == Component::gas ? s.gas : c == Component::stars ? s.stars : s.dark_matter;
}

bool is_galaxy(const io::Snapshot& s) {
  return s.dark_matter.count > 0 || s.stars.count > 0;
}

std::vector<Component> galaxy_components(const io::Snapshot& s) {
  std::vector<Component> out;
  for (Component c : {Component::gas, Component::stars, Component::dark_matter}) {
    const io::ParticleGroup& g = component_group(s, c);
    if (g.count > 0 && g.find("Coordinates") && g.find("Masses")) out.push_back(c);
  }
  return out;
}

GalaxyCentre galaxy_centre(const io::Snapshot& s) {
  for (Component c : {Component::stars, Component::dark_matter, Component::gas}) {
    const Points p = points_of(component_group(s, c));
    if (p.x.empty()) continue;
    const std::string of =
        std::string(" of the ") + (c == Component::dark_matter ? "dark matter" : component_name(c));
    if (!p.phi.empty() && c != Component::gas) return {most_bound(p), "potential minimum" + of};
    return {shrinking_spheres(p), "shrinking-sphere centre of mass" + of};
  }
  return {{0, 0, 0}, "origin"};
}

}  // namespace orbita::maps
