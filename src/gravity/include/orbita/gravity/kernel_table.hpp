#pragma once
// Cubic Hermite tables of the kernel softening shapes phi_K(q) and g_K(q) (kernel_softening.hpp),
// so the close-pair loop of the tree walk can evaluate them in vectorised code (gathers) instead
// of one scalar piecewise-polynomial call per pair and per smoothing length.
//
// Grid: q_k = k / 512 on [0, R]; every piece boundary of Orbita's kernels is a multiple of 1/2,
// hence a grid node, so each cell lies inside one polynomial piece. Values and first derivatives
// at the nodes are exact (phi_K' = -g_K, g_K' = 4 pi sigma_3 f - 2 g_K / q), so the interpolant is
// C1 and its error is <= dq^4/384 max|y''''| ~ 4e-14 max|y''''|: below 1e-12 of the central values
// for the spline kernels (test KernelTable.MatchesExactShapes).
#include <cmath>
#include <vector>

#include "orbita/kernels/kernels.hpp"

namespace orbita::gravity {

struct KernelTable {
  static constexpr double kPerUnit = 512.0;
  double radius = 0;
  double last = 0;            // index of the last cell, as a double
  std::vector<double> pot;    // phi_K: 4 coefficients per cell, y = c0 + t (c1 + t (c2 + t c3))
  std::vector<double> force;  // g_K, same layout

  template <class K>
  static KernelTable make() {
    KernelTable t;
    t.radius = K::radius;
    const int cells = static_cast<int>(std::lround(K::radius * kPerUnit));
    t.last = cells - 1;
    t.pot.resize(4 * static_cast<std::size_t>(cells));
    t.force.resize(4 * static_cast<std::size_t>(cells));
    const double dq = 1.0 / kPerUnit, k4ps = 4.0 * 3.14159265358979323846 * K::sigma[2];
    // Inner-side values at the support radius (K::f(R) is 0 by definition; f(R-) may not be).
    const auto inner = [](double q) { return q < K::radius ? q : std::nextafter(q, 0.0); };
    const auto g = [&](double q) { return K::grav_force(inner(q)); };
    const auto dg = [&](double q) {
      const double qi = inner(q);
      return k4ps * K::f(qi) - 2.0 * K::grav_force_over_q(qi);
    };
    const auto p = [&](double q) { return K::grav_potential(inner(q)); };
    for (int k = 0; k < cells; ++k) {
      const double q0 = k * dq, q1 = (k + 1) * dq;
      hermite(p(q0), p(q1), -dq * g(q0), -dq * g(q1), &t.pot[4 * k]);
      hermite(g(q0), g(q1), dq * dg(q0), dq * dg(q1), &t.force[4 * k]);
    }
    return t;
  }

 private:
  // Coefficients in t in [0, 1] from end values y0, y1 and scaled slopes m0, m1.
  static void hermite(double y0, double y1, double m0, double m1, double* c) {
    c[0] = y0, c[1] = m0, c[2] = -3 * y0 - 2 * m0 + 3 * y1 - m1, c[3] = 2 * y0 + m0 - 2 * y1 + m1;
  }
};

// Softened potential and force of a unit mass at distance r with softening length h, from the
// table: phi_K(q)/h and g_K(q)/h^2 for q = r/h < R, Newtonian 1/r and 1/r^2 beyond (rinv = 1/r).
// Branch free so that it vectorises (always inlined: a call would leave the loop scalar);
// h = 0 (hinv = inf) selects the Newtonian branch.
[[gnu::always_inline]] inline void table_eval(const double* __restrict pot,
                                              const double* __restrict force, double last,
                                              double radius, double q, double hinv, double rinv,
                                              double& phi, double& g) {
  // Cell k = floor(q * 512) clamped to the last cell (q >= R is replaced below, and clamping x
  // first keeps the conversion defined for any q).
  double x = q * KernelTable::kPerUnit;
  x = x < last + 1 ? x : last + 1;
  double kd = static_cast<double>(static_cast<long>(x));
  kd = kd < last ? kd : last;
  const auto k = static_cast<long>(kd);
  const double t = x - kd;
  const double* a = pot + 4 * k;
  const double* b = force + 4 * k;
  const double pt = a[0] + t * (a[1] + t * (a[2] + t * a[3]));
  const double gt = b[0] + t * (b[1] + t * (b[2] + t * b[3]));
  const bool in = q < radius;
  phi = in ? pt * hinv : rinv;
  g = in ? gt * hinv * hinv : rinv * rinv;
}

}  // namespace orbita::gravity
