#include "orbita/gravity/mass_model.hpp"

#include <cmath>
#include <numbers>

namespace orbita::gravity {

namespace {

// NFW's m(x) = ln(1 + x) - x / (1 + x): M(r) = 4 pi rho_s r_s^3 m(r / r_s).
double nfw_m(double x) {
  return std::log1p(x) - x / (1.0 + x);
}

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

double NfwModel::rho_s() const {
  const double rs = scale();
  return virial_mass / (4 * std::numbers::pi * rs * rs * rs * nfw_m(concentration));
}

const char* model_name(const MassModel& m) {
  return std::visit(Overloaded{[](const PointMassModel&) { return "point_mass"; },
                               [](const PlummerModel&) { return "plummer"; },
                               [](const HernquistModel&) { return "hernquist"; },
                               [](const NfwModel&) { return "nfw"; },
                               [](const LogarithmicModel&) { return "logarithmic"; },
                               [](const MiyamotoNagaiModel&) { return "miyamoto_nagai"; },
                               [](const HarmonicModel&) { return "harmonic"; }},
                    m);
}

double potential(const MassModel& model, const Vec3& x) {
  const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2], r = std::sqrt(r2);
  return std::visit(
      Overloaded{[&](const PointMassModel& p) {
                   return -p.mass / std::sqrt(r2 + p.softening * p.softening);
                 },
                 [&](const PlummerModel& p) { return -p.mass / std::sqrt(r2 + p.scale * p.scale); },
                 [&](const HernquistModel& p) { return -p.mass / (r + p.scale); },
                 [&](const NfwModel& p) {
                   const double rs = p.scale(), k = 4 * std::numbers::pi * p.rho_s() * rs * rs * rs;
                   if (r < 1e-12 * rs) return -k / rs;  // the limit ln(1 + r/rs)/r -> 1/rs
                   return -k * std::log1p(r / rs) / r;
                 },
                 [&](const LogarithmicModel& p) {
                   const double R2 = x[0] * x[0] + x[1] * x[1], q = p.flattening;
                   return 0.5 * p.v0 * p.v0 *
                          std::log(p.core_radius * p.core_radius + R2 + x[2] * x[2] / (q * q));
                 },
                 [&](const MiyamotoNagaiModel& p) {
                   const double R2 = x[0] * x[0] + x[1] * x[1];
                   const double s = p.a + std::sqrt(x[2] * x[2] + p.b * p.b);
                   return -p.mass / std::sqrt(R2 + s * s);
                 },
                 [&](const HarmonicModel& p) { return 0.5 * p.nu * p.nu * r2; }},
      model);
}

Vec3 acceleration(const MassModel& model, const Vec3& x) {
  const double r2 = x.squaredNorm(), r = std::sqrt(r2);
  // Spherical models: a = -M(r)/r^3 x, written as -g(r)/r x.
  auto radial = [&](double g_over_r) -> Vec3 { return -g_over_r * x; };
  return std::visit(
      Overloaded{[&](const PointMassModel& p) {
                   const double s2 = r2 + p.softening * p.softening;
                   return radial(p.mass / (s2 * std::sqrt(s2)));
                 },
                 [&](const PlummerModel& p) {
                   const double s2 = r2 + p.scale * p.scale;
                   return radial(p.mass / (s2 * std::sqrt(s2)));
                 },
                 [&](const HernquistModel& p) {
                   if (r == 0) return Vec3(Vec3::Zero());
                   const double d = r + p.scale;
                   return radial(p.mass / (d * d * r));
                 },
                 [&](const NfwModel& p) {
                   if (r == 0) return Vec3(Vec3::Zero());
                   const double rs = p.scale();
                   const double M = 4 * std::numbers::pi * p.rho_s() * rs * rs * rs * nfw_m(r / rs);
                   return radial(M / (r2 * r));
                 },
                 [&](const LogarithmicModel& p) {
                   const double q2 = p.flattening * p.flattening;
                   const double D =
                       p.core_radius * p.core_radius + x[0] * x[0] + x[1] * x[1] + x[2] * x[2] / q2;
                   const double k = p.v0 * p.v0 / D;
                   return Vec3(-k * x[0], -k * x[1], -k * x[2] / q2);
                 },
                 [&](const MiyamotoNagaiModel& p) {
                   const double zb = std::sqrt(x[2] * x[2] + p.b * p.b), s = p.a + zb;
                   const double D2 = x[0] * x[0] + x[1] * x[1] + s * s;
                   const double k = p.mass / (D2 * std::sqrt(D2));
                   return Vec3(-k * x[0], -k * x[1], -k * x[2] * s / zb);
                 },
                 [&](const HarmonicModel& p) { return Vec3(-p.nu * p.nu * x); }},
      model);
}

double density(const MassModel& model, const Vec3& x) {
  const double r2 = x.squaredNorm(), r = std::sqrt(r2);
  return std::visit(Overloaded{[&](const PointMassModel&) { return 0.0; },
                               [&](const PlummerModel& p) {
                                 const double a2 = p.scale * p.scale;
                                 return 3 * p.mass / (4 * std::numbers::pi * a2 * p.scale) *
                                        std::pow(1 + r2 / a2, -2.5);
                               },
                               [&](const HernquistModel& p) {
                                 const double d = r + p.scale;
                                 return p.mass * p.scale / (2 * std::numbers::pi * r * d * d * d);
                               },
                               [&](const NfwModel& p) {
                                 const double s = r / p.scale();
                                 return p.rho_s() / (s * (1 + s) * (1 + s));
                               },
                               [&](const LogarithmicModel& p) {
                                 // Binney & Tremaine (2008) eq. 2.72a.
                                 const double q2 = p.flattening * p.flattening,
                                              rc2 = p.core_radius * p.core_radius;
                                 const double R2 = x[0] * x[0] + x[1] * x[1], z2 = x[2] * x[2];
                                 const double D = rc2 + R2 + z2 / q2;
                                 return p.v0 * p.v0 / (4 * std::numbers::pi * q2) *
                                        ((2 * q2 + 1) * rc2 + R2 + (2 - 1 / q2) * z2) / (D * D);
                               },
                               [&](const MiyamotoNagaiModel& p) {
                                 // Binney & Tremaine (2008) eq. 2.69a.
                                 const double R2 = x[0] * x[0] + x[1] * x[1], b2 = p.b * p.b;
                                 const double zb = std::sqrt(x[2] * x[2] + b2), s = p.a + zb;
                                 const double D = R2 + s * s;
                                 return b2 * p.mass / (4 * std::numbers::pi) *
                                        (p.a * R2 + (p.a + 3 * zb) * s * s) /
                                        (std::pow(D, 2.5) * zb * zb * zb);
                               },
                               [&](const HarmonicModel&) { return 0.0; }},
                    model);
}

double circular_velocity(const MassModel& m, double R) {
  const Vec3 a = acceleration(m, Vec3(R, 0, 0));
  return std::sqrt(std::max(0.0, -a[0] * R));
}

double enclosed_mass(const MassModel& model, double r) {
  return std::visit(
      Overloaded{
          [&](const PointMassModel& p) { return p.mass; },
          [&](const PlummerModel& p) {
            return p.mass * r * r * r / std::pow(r * r + p.scale * p.scale, 1.5);
          },
          [&](const HernquistModel& p) {
            const double d = r + p.scale;
            return p.mass * r * r / (d * d);
          },
          [&](const NfwModel& p) {
            const double rs = p.scale();
            return 4 * std::numbers::pi * p.rho_s() * rs * rs * rs * nfw_m(r / rs);
          },
          [&](const LogarithmicModel& p) { return r * std::pow(circular_velocity(p, r), 2); },
          [&](const MiyamotoNagaiModel& p) { return p.mass; },
          [&](const HarmonicModel&) { return 0.0; }},
      model);
}

double CompositeModel::potential(const Vec3& x) const {
  double s = 0;
  for (const auto& p : parts) s += gravity::potential(p, x);
  return s;
}

Vec3 CompositeModel::acceleration(const Vec3& x) const {
  Vec3 s = Vec3::Zero();
  for (const auto& p : parts) s += gravity::acceleration(p, x);
  return s;
}

double CompositeModel::density(const Vec3& x) const {
  double s = 0;
  for (const auto& p : parts) s += gravity::density(p, x);
  return s;
}

double CompositeModel::circular_velocity(double R) const {
  double s = 0;
  for (const auto& p : parts) s += std::pow(gravity::circular_velocity(p, R), 2);
  return std::sqrt(s);
}

double CompositeModel::enclosed_mass(double r) const {
  double s = 0;
  for (const auto& p : parts) s += gravity::enclosed_mass(p, r);
  return s;
}

}  // namespace orbita::gravity
