#include "orbita/maps/radial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "orbita/analysis/sedov.hpp"
#include "orbita/analysis/toy_star.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/maps/scene_parameter.hpp"

namespace orbita::maps {
namespace {

enum class Setup { sedov, toy_star, evrard, cloud, other };

Setup centred_setup(const io::Snapshot& s) {
  const std::string t = setup_type(s);
  if (t == "sedov") return Setup::sedov;
  if (t == "toy_star") return Setup::toy_star;
  if (t == "evrard") return Setup::evrard;
  if (t == "cloud") return Setup::cloud;
  return Setup::other;
}

const io::Dataset& need(const io::Snapshot& s, const std::string& name) {
  const io::Dataset* d = s.gas.find(name);
  if (!d) throw InputError("render: radial profile needs the gas dataset " + name);
  return *d;
}

// "5/3", "2", "1.4": an exponent or adiabatic index as a reader writes it.
std::string number_text(double e) {
  char buf[32];
  const double r = std::round(e), r3 = std::round(3 * e);
  if (std::abs(e - r) < 1e-9)
    std::snprintf(buf, sizeof buf, "%.0f", r);
  else if (std::abs(3 * e - r3) < 1e-9)
    std::snprintf(buf, sizeof buf, "%.0f/3", r3);
  else
    std::snprintf(buf, sizeof buf, "%.3g", e);
  return buf;
}

// Units of P / rho^gamma, whose exponents need not be integers: "L^4 M^-2/3 T^-2".
std::string entropy_units(const UnitSystem& u, const Dimension& P, const Dimension& rho,
                          double gamma) {
  const std::pair<const std::string*, double> parts[3] = {
      {&u.length_label, P.length - gamma * rho.length},
      {&u.mass_label, P.mass - gamma * rho.mass},
      {&u.time_label, P.time - gamma * rho.time}};
  std::string out;
  for (const auto& [label, e] : parts) {
    if (std::abs(e) < 1e-9) continue;
    if (!out.empty()) out += " ";
    const bool compound = label->find_first_of(" /") != std::string::npos;
    const bool one = std::abs(e - 1) < 1e-9;
    // Appended piecewise, as UnitSystem::label: "(" + label + ")" trips a gcc 12 -Wrestrict
    // false positive.
    const bool paren = compound && !one;
    if (paren) out += '(';
    out += *label;
    if (paren) out += ')';
    if (!one) {
      out += '^';
      out += number_text(e);
    }
  }
  return out.empty() ? "1" : out;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

// Bins of the radius: linear from 0, or logarithmic from the smallest positive radius; the bin
// of r, or -1 outside.
struct Bins {
  int n = 1;
  bool log = false;
  double lo = 0, hi = 1;
  int of(double r) const {
    const double x = log ? (r > 0 ? std::log(r / lo) / std::log(hi / lo) : -1.0) : r / hi;
    if (!(x >= 0)) return -1;
    return std::min(n - 1, int(x * n));
  }
};

// The particle values of the four panels, and their radius.
struct Values {
  std::vector<double> r, q[4];  // density, radial velocity, pressure, entropy (empty: none)
};

Values particle_values(const io::Snapshot& s, const ProfileCentre& c, double gamma) {
  const io::Dataset& pos = need(s, "Coordinates");
  const io::Dataset& rho = need(s, "Density");
  const io::Dataset* vel = s.gas.find("Velocities");
  const io::Dataset* P = s.gas.find("Pressure");
  const io::Dataset* u = s.gas.find("InternalEnergy");
  const std::size_t n = s.gas.count;
  const int dim = std::clamp(s.domain.dim, 1, 3);
  Values v;
  v.r.resize(n);
  v.q[0].resize(n);
  if (vel) v.q[1].resize(n);
  if (P || u) v.q[2].resize(n), v.q[3].resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double d[3] = {0, 0, 0}, r2 = 0, vr = 0;
    for (int a = 0; a < dim && a < pos.components; ++a) {
      d[a] = pos.values[i * pos.components + a] - c.position[a];
      r2 += d[a] * d[a];
    }
    const double r = std::sqrt(r2);
    v.r[i] = r;
    const double rho_i = rho.values[i];
    v.q[0][i] = rho_i;
    if (vel) {
      for (int a = 0; a < dim && a < vel->components; ++a)
        vr += (vel->values[i * vel->components + a] - c.velocity[a]) * d[a];
      v.q[1][i] = r > 0 ? vr / r : 0.0;
    }
    if (P || u) {
      const double p = P ? P->values[i] : (gamma - 1) * rho_i * u->values[i];
      v.q[2][i] = p;
      v.q[3][i] = rho_i > 0 ? p / std::pow(rho_i, gamma) : 0.0;
    }
  }
  return v;
}

struct Analytic {
  std::string name;
  std::function<analysis::Primitive(double)> at;
  double edge = 0;  // a jump (the shock) or kink (the star's surface), sampled on both sides
};

// The analytic state (rho, v_r, P) at radius r, when the run has one and its scene holds every
// parameter it needs (snapshots of older runs may lack some: then no line).
std::optional<Analytic> analytic(const io::Snapshot& s, Setup setup, double gamma) {
  auto has = [&s](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (s.parameter(k).empty()) return false;
    return true;
  };
  if (setup == Setup::sedov && s.time > 0 && has({"setup.pressure", "setup.energy", "setup.rho"})) {
    const double P0 = number_parameter(s, "setup.pressure");
    const auto st = std::make_shared<analysis::SedovTaylor>(
        gamma, 3, number_parameter(s, "setup.energy"), number_parameter(s, "setup.rho"));
    const double t = s.time;
    // Beyond the shock the undisturbed gas: the solution's cold medium at the setup's pressure.
    return Analytic{"Sedov-Taylor solution",
                    [st, t, P0](double r) {
                      analysis::Primitive p = st->sample(r, t);
                      if (r >= st->shock_radius(t)) p.P = P0;
                      return p;
                    },
                    st->shock_radius(t)};
  }
  if (setup == Setup::toy_star &&
      has({"eos.K", "setup.amplitude", "external.nu", "setup.radius"})) {
    // The self-similar solution holds for P = K rho^2 (gamma = 2) only.
    if (std::abs(gamma - 2) > 1e-12 || s.parameter("eos.type") != "\"polytropic\"")
      return std::nullopt;
    const double K = number_parameter(s, "eos.K");
    const analysis::ToyStarState st = analysis::toy_star_state(
        number_parameter(s, "setup.amplitude"), K, number_parameter(s, "external.nu"),
        number_parameter(s, "setup.radius"), s.time);
    return Analytic{"toy star solution",
                    [st, K](double r) {
                      const double rho = st.density(r);
                      return analysis::Primitive{rho, st.velocity(r), K * rho * rho};
                    },
                    st.radius()};
  }
  return std::nullopt;
}

double log10_or_nan(double v) {
  return v > 0 ? std::log10(v) : std::nan("");
}

}  // namespace

bool is_centred_run(const io::Snapshot& s) {
  return centred_setup(s) != Setup::other;
}

std::optional<ProfileCentre> profile_centre(const io::Snapshot& s) {
  const Setup setup = centred_setup(s);
  if (setup == Setup::other || s.gas.count == 0) return std::nullopt;
  ProfileCentre c;
  if (setup == Setup::sedov || setup == Setup::toy_star) return c;
  c.centre_of_mass = true;
  const io::Dataset& pos = need(s, "Coordinates");
  const io::Dataset* m = s.gas.find("Masses");
  const io::Dataset* vel = s.gas.find("Velocities");
  double M = 0;
  for (std::size_t i = 0; i < s.gas.count; ++i) {
    const double mi = m ? m->values[i] : 1.0;
    M += mi;
    for (int a = 0; a < 3 && a < pos.components; ++a) {
      c.position[a] += mi * pos.values[i * pos.components + a];
      if (vel && a < vel->components) c.velocity[a] += mi * vel->values[i * vel->components + a];
    }
  }
  for (int a = 0; a < 3; ++a) c.position[a] /= M, c.velocity[a] /= M;
  return c;
}

std::array<ProfilePanel, 4> radial_profile(const io::Snapshot& s, const RadialProfileOptions& o) {
  const Setup setup = centred_setup(s);
  const std::optional<ProfileCentre> centre = profile_centre(s);
  if (!centre) throw InputError("render: radial profiles need the gas of a centred run");
  const std::string gamma_key = s.parameter("eos.gamma");
  const double gamma = gamma_key.empty() ? 5.0 / 3.0 : number_parameter(s, "eos.gamma");
  const Values v = particle_values(s, *centre, gamma);
  const std::size_t n = v.r.size();
  const bool collapse = setup == Setup::evrard || setup == Setup::cloud;
  // log10 per panel: density, radial velocity, pressure, entropy.
  const bool log_q[4] = {collapse, false, collapse, collapse || setup == Setup::sedov};

  // Radial bins: ~2 per interparticle spacing along a radius in 3D (n^(1/3)), 10 particles per
  // bin in 1D; 10..100.
  Bins b;
  b.log = collapse;
  const int dim = std::clamp(s.domain.dim, 1, 3);
  const double per_axis = dim == 1 ? double(n) / 10 : 2 * std::cbrt(double(n));
  b.n = o.bins > 0 ? o.bins : std::clamp(int(std::lround(per_axis)), 10, 100);
  b.hi = *std::max_element(v.r.begin(), v.r.end());
  b.lo = b.hi;
  for (double r : v.r)
    if (r > 0) b.lo = std::min(b.lo, r);
  if (!(b.hi > 0)) b.hi = 1;  // every particle at the centre
  if (!(b.lo < b.hi)) b.lo = 1e-3 * b.hi;

  const std::string L = s.units.label(need(s, "Coordinates").info.dim);
  const Dimension rho_dim = need(s, "Density").info.dim;
  const io::Dataset* P = s.gas.find("Pressure");
  const Dimension P_dim = P ? P->info.dim : dim::pressure;
  const io::Dataset* vel = s.gas.find("Velocities");
  const std::string units[4] = {
      s.units.label(rho_dim), s.units.label(vel ? vel->info.dim : dim::velocity),
      s.units.label(P_dim), entropy_units(s.units, P_dim, rho_dim, gamma)};
  const std::string g = number_text(gamma);
  std::string entropy = "entropy A = P / rho^";
  if (g.find('/') != std::string::npos) {
    entropy += '(';
    entropy += g;
    entropy += ')';
  } else {
    entropy += g;
  }
  const std::string symbols[4] = {"density rho", "radial velocity v_r", "pressure P", entropy};
  const char* titles[4] = {"Density", "Radial velocity", "Pressure", "Entropy"};
  const std::string x_label = (collapse ? "log10 radius r [" : "radius r [") + L + "]";
  auto x_of = [&](double r) { return collapse ? log10_or_nan(r) : r; };

  std::array<ProfilePanel, 4> panels;
  const std::size_t stride = std::max<std::size_t>(1, (n + o.max_points - 1) / o.max_points);
  for (int q = 0; q < 4; ++q) {
    ProfilePanel& p = panels[q];
    p.title = titles[q];
    p.x_label = x_label;
    p.y_label = (log_q[q] ? "log10 " : "") + symbols[q] + " [" + units[q] + "]";
    if (v.q[q].empty()) continue;
    auto y_of = [&](double y) { return log_q[q] ? log10_or_nan(y) : y; };
    // Points: every stride-th particle (non-finite ones, e.g. log10 of 0, left out).
    for (std::size_t i = 0; i < n; i += stride) {
      const double x = x_of(v.r[i]), y = y_of(v.q[q][i]);
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      p.x.push_back(x);
      p.y.push_back(y);
    }
    // Binned mean over every particle, at the mean radius of the bin's particles.
    std::vector<std::vector<double>> in(b.n), rs(b.n);
    for (std::size_t i = 0; i < n; ++i) {
      const int k = b.of(v.r[i]);
      if (k < 0) continue;
      in[k].push_back(v.q[q][i]);
      rs[k].push_back(v.r[i]);
    }
    for (int k = 0; k < b.n; ++k) {
      if (in[k].empty()) continue;
      const double x = x_of(mean_of(rs[k])), y = y_of(mean_of(in[k]));
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      p.mean_x.push_back(x);
      p.mean_y.push_back(y);
    }
  }

  if (const std::optional<Analytic> a = analytic(s, setup, gamma)) {
    // Drawn over the particles' radial range. On log10 axes the line keeps to within a decade
    // above the particles: the Sedov entropy diverges at the centre, and would otherwise set the
    // axis.
    constexpr int kSamples = 1000;
    double top[4];
    for (int q = 0; q < 4; ++q) {
      const auto& y = panels[q].y;
      top[q] = 1e300;
      if (y.empty() || !log_q[q]) continue;
      top[q] = *std::max_element(y.begin(), y.end()) + 1.0;
    }
    std::vector<double> radii;
    for (int k = 0; k <= kSamples; ++k) radii.push_back(b.hi * k / kSamples);
    if (a->edge > 0 && a->edge < b.hi) {
      radii.push_back(a->edge * (1 - 1e-9));
      radii.push_back(a->edge);
      std::sort(radii.begin(), radii.end());
    }
    for (const double r : radii) {
      const analysis::Primitive e = a->at(r);
      const double x = x_of(r);
      const double values[4] = {e.rho, e.u, e.P, e.rho > 0 ? e.P / std::pow(e.rho, gamma) : 0.0};
      for (int q = 0; q < 4; ++q) {
        ProfilePanel& p = panels[q];
        if (p.y.empty()) continue;
        const double y = log_q[q] ? log10_or_nan(values[q]) : values[q];
        if (!std::isfinite(x) || !std::isfinite(y) || y > top[q]) continue;
        p.ex_x.push_back(x);
        p.ex_y.push_back(y);
      }
    }
    for (ProfilePanel& p : panels) p.exact_name = a->name;
  }
  return panels;
}

}  // namespace orbita::maps
