// The per-step state check: non-finite values, h <= 0 and density <= 0 stop a run at once, with
// the particle and the field named (run.cpp adds the time, the step and the last checkpoint).
#include "orbita/sim/health_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <limits>

namespace orbita::sim {

namespace {

struct GasField {
  const char* name;
  const std::vector<double>* values;
  bool positive;  // must also be > 0
};

std::vector<GasField> gas_fields(const GasFieldsView& g) {
  return {{"position", g.x, false},        {"position", g.y, false},
          {"position", g.z, false},        {"velocity", g.vx, false},
          {"velocity", g.vy, false},       {"velocity", g.vz, false},
          {"acceleration", g.ax, false},   {"acceleration", g.ay, false},
          {"acceleration", g.az, false},   {"mass", g.m, false},
          {"internal energy", g.u, false}, {"pressure", g.P, false},
          {"smoothing length", g.h, true}, {"density", g.rho, true}};
}

bool bad(double v, bool positive) {
  return !std::isfinite(v) || (positive && !(v > 0));
}

std::optional<Fault> gas_fault(const GasFieldsView& g) {
  const auto fields = gas_fields(g);
  const std::size_t n = g.m->size();
  for (const auto& f : fields)
    if (f.values->size() != n) return std::nullopt;  // a field the model does not output
  constexpr std::size_t kThreadedFrom = 4096;
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t first = kNone;
  // Threads only where they pay for their start: a small set is checked in less time than a
  // parallel region takes to open.
#pragma omp parallel for reduction(min : first) schedule(static) if (n >= kThreadedFrom)
  for (std::size_t i = 0; i < n; ++i) {
    bool any = false;
    for (const auto& f : fields) any = any || bad((*f.values)[i], f.positive);
    if (any && i < first) first = i;
  }
  if (first == kNone) return std::nullopt;
  for (const auto& f : fields) {
    const double v = (*f.values)[first];
    if (bad(v, f.positive)) {
      Fault fault;
      fault.id = first < g.id->size() ? (*g.id)[first] : first;
      fault.field = f.name;
      fault.value = v;
      return fault;
    }
  }
  return std::nullopt;
}

std::optional<Fault> body_fault(const PointMasses& b) {
  for (std::size_t k = 0; k < b.size(); ++k) {
    auto check = [&](const char* field, const double* v, int components) -> std::optional<Fault> {
      for (int c = 0; c < components; ++c)
        if (!std::isfinite(v[c])) {
          Fault f;
          f.body = true;
          f.id = k < b.id.size() ? b.id[k] : k;
          f.name = k < b.name.size() ? b.name[k] : std::string();
          f.field = field;
          f.value = v[c];
          return f;
        }
      return std::nullopt;
    };
    if (auto f = check("mass", &b.mass[k], 1)) return f;
    if (k < b.pos.size())
      if (auto f = check("position", b.pos[k].data(), 3)) return f;
    if (k < b.vel.size())
      if (auto f = check("velocity", b.vel[k].data(), 3)) return f;
    if (k < b.acc.size())
      if (auto f = check("acceleration", b.acc[k].data(), 3)) return f;
  }
  return std::nullopt;
}

}  // namespace

std::string Fault::describe() const {
  if (body)
    return fmt::format("body {}{}: {} = {}", id, name.empty() ? "" : " (" + name + ")", field,
                       value);
  return fmt::format("gas particle {}: {} = {}", id, field, value);
}

std::optional<Fault> find_fault(const GasFieldsView& gas, const PointMasses& bodies) {
  if (auto f = gas_fault(gas)) return f;
  return body_fault(bodies);
}

}  // namespace orbita::sim
