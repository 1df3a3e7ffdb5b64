#pragma once
// The lecture's Gaussian kernel W = exp(-q^2) / (pi^{3/2} h^3), truncated at q = R = 3 (where
// f = e^{-9} = 1.2e-4 of the central value) and renormalised so that the truncated kernel
// integrates to exactly one in each dimension:
//   1D: sigma = 1/(sqrt(pi) erf(R))
//   2D: sigma = 1/(pi (1 - e^{-R^2}))
//   3D: sigma = 1/(pi^{3/2} erf(R) - 2 pi R e^{-R^2})
// Softened gravity (3D): M(q) = 4 pi sigma [sqrt(pi)/4 erf(q) - q e^{-q^2}/2] and
// 4 pi sigma \int_q^R x e^{-x^2} dx = 2 pi sigma (e^{-q^2} - e^{-R^2}).
#include <cmath>
#include <numbers>
#include <string_view>

#include "orbita/kernels/kind.hpp"

namespace orbita::kernels {

struct GaussianKernel {
  static constexpr KernelKind kind = KernelKind::gaussian;
  static constexpr std::string_view name = "gaussian";
  static constexpr double radius = 3.0;
  // erf(3) and e^{-9} to double precision (constexpr std::erf is not available in C++20).
  static constexpr double erf_r = 0.99997790950300141456;
  static constexpr double exp_r2 = 1.2340980408667954950e-4;
  static constexpr double pi = std::numbers::pi;
  static constexpr double sqrt_pi = 1.7724538509055160273;
  static constexpr std::array<double, 3> sigma{
      1.0 / (sqrt_pi * erf_r), 1.0 / (pi * (1.0 - exp_r2)),
      1.0 / (pi * sqrt_pi * erf_r - 2.0 * pi * radius * exp_r2)};

  static double f(double q) { return q < radius ? std::exp(-q * q) : 0.0; }
  static double df(double q) { return q < radius ? -2.0 * q * std::exp(-q * q) : 0.0; }
  static double df_over_q(double q) { return q < radius ? -2.0 * std::exp(-q * q) : 0.0; }
  static void f_df(double q, double& f, double& df) {
    f = q < radius ? std::exp(-q * q) : 0.0;
    df = -2.0 * q * f;
  }

  // Enclosed mass fraction M(q).
  static double grav_mass(double q) {
    if (q >= radius) return 1.0;
    const double K = 4.0 * pi * sigma[2];
    return K * (0.25 * sqrt_pi * std::erf(q) - 0.5 * q * std::exp(-q * q));
  }
  static double grav_force(double q) {
    if (q >= radius) return 1.0 / (q * q);
    return grav_force_over_q(q) * q;
  }
  static double grav_force_over_q(double q) {
    if (q >= radius) return 1.0 / (q * q * q);
    if (q < 1e-3) {
      // Series of M(q)/q^3 = K (1/3 - q^2/5 + q^4/14 - ...), avoiding cancellation.
      const double q2 = q * q;
      return 4.0 * pi * sigma[2] * (1.0 / 3.0 - q2 / 5.0 + q2 * q2 / 14.0);
    }
    return grav_mass(q) / (q * q * q);
  }
  static double grav_potential(double q) {
    if (q >= radius) return 1.0 / q;
    const double K = 4.0 * pi * sigma[2];
    const double outer = 0.5 * K * (std::exp(-q * q) - exp_r2);
    if (q < 1e-3) return q * q * grav_force_over_q(q) + outer;
    return grav_mass(q) / q + outer;
  }
  static double grav_dphidh(double q) {
    if (q >= radius) return 0.0;
    return q * grav_force(q) - grav_potential(q);
  }
};

}  // namespace orbita::kernels
