#pragma once
// Adapter turning a kernel specification (name, support radius, per-dimension normalisation,
// piecewise shape) into the stateless kernel interface used by Orbita:
//   K::name, K::radius, K::sigma[dim-1],
//   K::f(q), K::df(q), K::df_over_q(q), K::f_df(q, f, df),
//   K::grav_potential(q), K::grav_force(q), K::grav_force_over_q(q), K::grav_dphidh(q).
#include <numbers>

#include "orbita/kernels/piecewise.hpp"

namespace orbita::kernels {

template <class Spec>
struct PolynomialKernel : Spec {
  static constexpr double f(double q) { return Spec::shape.f(q); }
  static constexpr double df(double q) { return Spec::shape.df(q); }
  static constexpr double df_over_q(double q) { return Spec::shape.df_over_q(q); }
  static constexpr void f_df(double q, double& f, double& df) { Spec::shape.f_df(q, f, df); }
  static constexpr double grav_potential(double q) { return Spec::shape.grav_potential(q); }
  static constexpr double grav_force(double q) { return Spec::shape.grav_force(q); }
  static constexpr double grav_force_over_q(double q) { return Spec::shape.grav_force_over_q(q); }
  static constexpr double grav_dphidh(double q) { return Spec::shape.grav_dphidh(q); }
};

}  // namespace orbita::kernels
