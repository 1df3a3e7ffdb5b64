#include "orbita/galaxy/profiles.hpp"

#include <cmath>
#include <numbers>
#include <optional>

namespace orbita::galaxy {

RadialFunction model_density(const gravity::MassModel& m) {
  return [m](double r) { return gravity::density(m, Vec3(r, 0, 0)); };
}

RadialFunction model_mass(const gravity::MassModel& m) {
  return [m](double r) { return gravity::enclosed_mass(m, r); };
}

namespace {

// d ln rho / dr and its derivative: Plummer rho ∝ (r^2 + a^2)^(-5/2), Hernquist
// rho ∝ 1/(r (r + a)^3), NFW rho ∝ 1/(r (r + r_s)^2).
struct LogSlopes {
  double L1, dL1;
};
std::optional<LogSlopes> log_slopes(const gravity::MassModel& m, double r) {
  if (const auto* p = std::get_if<gravity::PlummerModel>(&m)) {
    const double s = r * r + p->scale * p->scale;
    return LogSlopes{-5 * r / s, -5 / s + 10 * r * r / (s * s)};
  }
  const auto cusp = [r](double a, double n) {
    return LogSlopes{-1 / r - n / (r + a), 1 / (r * r) + n / ((r + a) * (r + a))};
  };
  if (const auto* h = std::get_if<gravity::HernquistModel>(&m)) return cusp(h->scale, 3);
  if (const auto* n = std::get_if<gravity::NfwModel>(&m)) return cusp(n->scale(), 2);
  return std::nullopt;
}

}  // namespace

RadialFunction model_drho(const gravity::MassModel& m) {
  if (!log_slopes(m, 1.0)) return {};
  return [m](double r) { return gravity::density(m, Vec3(r, 0, 0)) * log_slopes(m, r)->L1; };
}

RadialFunction model_d2rho(const gravity::MassModel& m) {
  if (!log_slopes(m, 1.0)) return {};
  return [m](double r) {
    const LogSlopes l = *log_slopes(m, r);
    return gravity::density(m, Vec3(r, 0, 0)) * (l.L1 * l.L1 + l.dL1);
  };
}

double exponential_disc_mass(double M, double Rd, double r) {
  const double x = r / Rd;
  return M * (1.0 - (1.0 + x) * std::exp(-x));
}

double exponential_disc_spherical_density(double M, double Rd, double r) {
  // dM/dr = M r e^{-r/Rd} / Rd^2.
  return M * std::exp(-r / Rd) / (Rd * Rd * 4 * std::numbers::pi * r);
}

SphericalSystem composite_system(const gravity::MassModel& tracer,
                                 const std::vector<gravity::MassModel>& others,
                                 const std::vector<DiscMass>& discs) {
  std::vector<gravity::MassModel> all{tracer};
  all.insert(all.end(), others.begin(), others.end());
  SphericalSystem s;
  s.tracer_density = model_density(tracer);
  s.tracer_mass = model_mass(tracer);
  s.tracer_drho = model_drho(tracer);
  s.tracer_d2rho = model_d2rho(tracer);
  s.total_mass = [all, discs](double r) {
    double M = 0;
    for (const auto& m : all) M += gravity::enclosed_mass(m, r);
    for (const auto& d : discs) M += exponential_disc_mass(d.mass, d.scale_length, r);
    return M;
  };
  s.total_density = [all, discs](double r) {
    double rho = 0;
    for (const auto& m : all) rho += gravity::density(m, Vec3(r, 0, 0));
    for (const auto& d : discs)
      rho += exponential_disc_spherical_density(d.mass, d.scale_length, r);
    return rho;
  };
  return s;
}

SphericalSystem self_consistent_system(const gravity::MassModel& tracer) {
  SphericalSystem s = composite_system(tracer, {}, {});
  s.potential = [tracer](double r) { return gravity::potential(tracer, Vec3(r, 0, 0)); };
  return s;
}

double hernquist_df(double eps, double M, double a) {
  if (!(eps > 0)) return 0.0;
  const double q2 = eps * a / M, q = std::sqrt(q2), vg = std::sqrt(M / a);
  if (!(q < 1)) return 0.0;  // eps reaches Psi(0) = M/a only at the centre
  const double pre = M / (8 * std::sqrt(2.0) * std::numbers::pi * std::numbers::pi *
                          std::numbers::pi * a * a * a * vg * vg * vg);
  const double w = 1.0 - q2;
  return pre / std::pow(w, 2.5) *
         (3 * std::asin(q) + q * std::sqrt(w) * (1 - 2 * q2) * (8 * q2 * q2 - 8 * q2 - 3));
}

double plummer_df(double eps, double M, double a) {
  if (!(eps > 0)) return 0.0;
  return 24 * std::sqrt(2.0) * a * a /
         (7 * std::numbers::pi * std::numbers::pi * std::numbers::pi * M * M * M * M) *
         std::pow(eps, 3.5);
}

}  // namespace orbita::galaxy
