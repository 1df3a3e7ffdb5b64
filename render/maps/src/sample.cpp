// Gathering gas arrays for the interpolators (sample.hpp).
#include "orbita/maps/sample.hpp"

#include <cmath>

#include "orbita/core/errors.hpp"

namespace orbita::maps {
namespace {

const FieldView& require(const ParticleGroupView& g, const std::string& name, int components) {
  const FieldView* f = g.find(name);
  if (!f || f->components != components)
    throw InputError("render: gas has no " + std::string(components == 3 ? "3-vector" : "scalar") +
                     " field '" + name + "'");
  return *f;
}

std::string available(const ParticleGroupView& g) {
  std::string s;
  for (const auto& f : g.fields) s += (s.empty() ? "" : ", ") + f.info.name;
  return s;
}

}  // namespace

SphSample gather(const ParticleGroupView& gas, const std::string& field, Axis axis) {
  const auto ax = plane_axes(axis);
  const FieldView& x = require(gas, "Coordinates", 3);
  const FieldView& m = require(gas, "Masses", 1);
  const FieldView& h = require(gas, "SmoothingLength", 1);
  SphSample p;
  p.field = field;
  p.density = field == "Density";
  const std::size_t n = gas.count;
  p.u.resize(n), p.v.resize(n), p.w.resize(n), p.m.resize(n), p.h.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.u[i] = x.at(i, ax.u), p.v[i] = x.at(i, ax.v), p.w[i] = x.at(i, ax.w);
    p.m[i] = m.at(i), p.h[i] = h.at(i);
    if (!(p.h[i] > 0) || !std::isfinite(p.h[i]))
      throw InputError("render: gas particle " + std::to_string(i) +
                       " has a non-positive smoothing length");
  }
  if (p.density) return p;

  const FieldView& rho = require(gas, "Density", 1);
  p.rho.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.rho[i] = rho.at(i);
  // "Name" (scalar) or "Name.x|y|z|norm" (vector component or magnitude).
  std::string base = field;
  int comp = -1;  // -1 scalar, 0..2 component, 3 norm
  if (const auto dot = field.rfind('.'); dot != std::string::npos) {
    const std::string c = field.substr(dot + 1);
    if (c == "x" || c == "y" || c == "z" || c == "norm") {
      base = field.substr(0, dot);
      comp = c == "norm" ? 3 : c[0] - 'x';
    }
  }
  const FieldView* f = gas.find(base);
  if (!f)
    throw InputError("render: gas has no field '" + base + "' (available: " + available(gas) + ")");
  if (f->components == 3 && comp < 0)
    throw InputError("render: field '" + base + "' is a vector: use " + base +
                     ".x, .y, .z or .norm");
  if (f->components == 1 && comp >= 0)
    throw InputError("render: field '" + base + "' is a scalar: drop the component suffix");
  p.a.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (comp < 0)
      p.a[i] = f->at(i);
    else if (comp < 3)
      p.a[i] = f->at(i, comp);
    else
      p.a[i] = std::sqrt(f->at(i, 0) * f->at(i, 0) + f->at(i, 1) * f->at(i, 1) +
                         f->at(i, 2) * f->at(i, 2));
  }
  return p;
}

}  // namespace orbita::maps
