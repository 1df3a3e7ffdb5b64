#include "orbita/compare/analytic.hpp"

#include <cmath>

#include "orbita/analysis/kepler.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::compare {

namespace {

double number(const io::Snapshot& s, const std::string& key) {
  const std::string v = s.parameter(key);
  if (v.empty()) throw InputError("compare: the snapshot's parameters lack " + key);
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    throw InputError("compare: parameter " + key + " = " + v + " is not a number");
  }
}

const io::Dataset& dataset(const io::ParticleGroup& g, const std::string& name) {
  const io::Dataset* d = g.find(name);
  if (!d) throw InputError("compare: a snapshot lacks " + name);
  return *d;
}

// Toy star: A(t), C(t) from dA/dt = 4 K C - nu^2 - A^2, dC/dt = -3 A C (RK4), H from the mass
// M = (4/3) H^{3/2} / C^{1/2} of rho = H - C x^2 (which stays fixed).
void toy_star_state(double A0, double K, double nu, double R, double t, double& A, double& C,
                    double& H) {
  const double C0 = nu * nu / (4 * K), H0 = C0 * R * R;
  const double M = 4.0 / 3.0 * std::pow(H0, 1.5) / std::sqrt(C0);
  auto f = [&](double a, double c, double& da, double& dc) {
    da = 4 * K * c - nu * nu - a * a;
    dc = -3 * a * c;
  };
  A = A0, C = C0;
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(t) / 1e-3)));
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    double a1, c1, a2, c2, a3, c3, a4, c4;
    f(A, C, a1, c1);
    f(A + 0.5 * h * a1, C + 0.5 * h * c1, a2, c2);
    f(A + 0.5 * h * a2, C + 0.5 * h * c2, a3, c3);
    f(A + h * a3, C + h * c3, a4, c4);
    A += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    C += h / 6 * (c1 + 2 * c2 + 2 * c3 + c4);
  }
  H = std::pow(3 * M * std::sqrt(C) / 4, 2.0 / 3.0);
}

}  // namespace

Solution solution_of(const io::Snapshot& s) {
  const std::string setup = s.parameter("setup.type");
  if (s.gas.count > 0) {
    if (setup == "\"sod\"") return Solution::sod;
    if (setup == "\"sedov\"") return Solution::sedov;
    if (setup == "\"toy_star\"") return Solution::toy_star;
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
  switch (kind_) {
    case Solution::sod: {
      const analysis::Primitive L{number(s, "setup.rho_left"), 0.0, number(s, "setup.P_left")};
      const analysis::Primitive R{number(s, "setup.rho_right"), 0.0, number(s, "setup.P_right")};
      riemann_.emplace(L, R, number(s, "eos.gamma"));
      mirror_.emplace(R, L, number(s, "eos.gamma"));
      break;
    }
    case Solution::sedov:
      sedov_.emplace(number(s, "eos.gamma"), 3, number(s, "setup.energy"), number(s, "setup.rho"));
      break;
    case Solution::toy_star:
      p_ = {number(s, "setup.amplitude"), number(s, "eos.K"), number(s, "external.nu"),
            number(s, "setup.radius")};
      break;
    default:
      throw InputError("compare: no analytic gas solution for this run");
  }
}

ExactState GasSolution::at(double q, double t) const {
  if (riemann_) {
    // The periodic tube [-1, 1): the interface at x = 0 and its mirror at x = +-1.
    auto xi = [t](double d) { return t > 0 ? d / t : (d < 0 ? -1e300 : 1e300); };
    const analysis::Primitive w = q > 0.5    ? mirror_->sample(xi(q - 1.0))
                                  : q < -0.5 ? mirror_->sample(xi(q + 1.0))
                                             : riemann_->sample(xi(q));
    return {w.rho, w.u, w.P};
  }
  if (sedov_) {
    const analysis::Primitive w = sedov_->sample(q, t);
    return {w.rho, w.u, w.P};
  }
  double A, C, H;
  toy_star_state(p_[0], p_[1], p_[2], p_[3], t, A, C, H);
  const double rho = std::max(0.0, H - C * q * q);
  return {rho, rho > 0 ? A * q : 0.0, p_[1] * rho * rho};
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
