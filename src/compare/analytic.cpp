#include "orbita/compare/analytic.hpp"

#include <cmath>

#include "orbita/analysis/kepler.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/maps/scene_parameter.hpp"
#include "orbita/maps/shock_tube.hpp"

namespace orbita::compare {

namespace {

const io::Dataset& dataset(const io::ParticleGroup& g, const std::string& name) {
  const io::Dataset* d = g.find(name);
  if (!d) throw InputError("compare: a snapshot lacks " + name);
  return *d;
}

}  // namespace

Solution solution_of(const io::Snapshot& s) {
  const std::string setup = maps::setup_type(s);
  if (s.gas.count > 0) {
    if (setup == "sod") return Solution::sod;
    if (setup == "sedov") return Solution::sedov;
    if (setup == "toy_star") return Solution::toy_star;
    return Solution::none;
  }
  return s.points.count == 2 ? Solution::kepler : Solution::none;
}

std::string solution_name(Solution k) {
  switch (k) {
    case Solution::sod:
      return "exact Riemann solution (Sod)";
    case Solution::sedov:
      return "Sedov-Taylor solution";
    case Solution::toy_star:
      return "toy star self-similar solution";
    case Solution::kepler:
      return "Kepler orbit";
    default:
      return "none";
  }
}

GasSolution::GasSolution(const io::Snapshot& s) : kind_(solution_of(s)) {
  auto number = [&s](const std::string& key) { return maps::number_parameter(s, key); };
  switch (kind_) {
    case Solution::sod: {
      const analysis::Primitive L{number("setup.rho_left"), 0.0, number("setup.P_left")};
      const analysis::Primitive R{number("setup.rho_right"), 0.0, number("setup.P_right")};
      riemann_.emplace(L, R, number("eos.gamma"));
      mirror_.emplace(R, L, number("eos.gamma"));
      break;
    }
    case Solution::sedov:
      sedov_.emplace(number("eos.gamma"), 3, number("setup.energy"), number("setup.rho"));
      break;
    case Solution::toy_star:
      p_ = {number("setup.amplitude"), number("eos.K"), number("external.nu"),
            number("setup.radius")};
      break;
    default:
      throw InputError("compare: no analytic gas solution for this run");
  }
}

ExactState GasSolution::at(double q, double t) const {
  if (riemann_) {
    const analysis::Primitive w = maps::tube_exact(*riemann_, *mirror_, q, t);
    return {w.rho, w.u, w.P};
  }
  if (sedov_) {
    const analysis::Primitive w = sedov_->sample(q, t);
    return {w.rho, w.u, w.P};
  }
  // The toy star's A, C, H integrated from t = 0 once per time asked (every particle of a
  // snapshot asks for the same one).
  if (!(toy_time_ == t)) {
    toy_ = analysis::toy_star_state(p_[0], p_[1], p_[2], p_[3], t);
    toy_time_ = t;
  }
  const double rho = toy_.density(q);
  return {rho, rho > 0 ? toy_.velocity(q) : 0.0, p_[1] * rho * rho};
}

double GasSolution::coordinate(Solution k, const io::Snapshot& s, std::size_t i) {
  const io::Dataset& x = dataset(s.gas, "Coordinates");
  const double* r = x.values.data() + 3 * i;
  if (k == Solution::sedov) return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  return r[0];
}

L1 density_l1(const io::Snapshot& s) {
  const GasSolution sol(s);
  const io::Dataset& rho = dataset(s.gas, "Density");
  L1 out;
  out.over = sol.kind() == Solution::sod ? "particles with |x| < 0.5" : "all particles";
  double sum = 0;
  for (std::size_t i = 0; i < s.gas.count; ++i) {
    const double q = GasSolution::coordinate(sol.kind(), s, i);
    if (sol.kind() == Solution::sod && !(std::abs(q) < 0.5)) continue;
    const double exact = sol.at(q, s.time).rho;
    sum += std::abs(rho.values[i] - exact);
    ++out.particles;
  }
  if (out.particles == 0) throw InputError("compare: no particle in the L1 region");
  out.value = sum / static_cast<double>(out.particles);
  return out;
}

double kepler_position_error(const io::Snapshot& first, const io::Snapshot& last) {
  auto rel = [](const io::Snapshot& s, const char* name) {
    const io::Dataset& d = dataset(s.points, name);
    return analysis::Vec3L{d.values[3] - d.values[0], d.values[4] - d.values[1],
                           d.values[5] - d.values[2]};
  };
  const io::Dataset& m = dataset(first.points, "Masses");
  const long double mu = static_cast<long double>(m.values[0]) + m.values[1];  // G = 1
  const auto r0 = rel(first, "Coordinates"), v0 = rel(first, "Velocities");
  const auto ref = analysis::kepler_propagate(mu, r0, v0, last.time - first.time);
  const auto r = rel(last, "Coordinates");
  long double d2 = 0, n2 = 0;
  for (int c = 0; c < 3; ++c) {
    d2 += (r[c] - ref.r[c]) * (r[c] - ref.r[c]);
    n2 += r0[c] * r0[c];
  }
  return static_cast<double>(std::sqrt(d2 / n2));
}

}  // namespace orbita::compare
