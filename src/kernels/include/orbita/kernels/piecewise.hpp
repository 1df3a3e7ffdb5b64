#pragma once
// Piecewise-polynomial kernel shapes, built and integrated at compile time.
//
// A shape f(q) is a polynomial in q on each interval [b_{p-1}, b_p) with b_{-1} = 0 and the last
// break b_{P-1} = R the support radius (in units of h). Besides f and df/dq the shape carries the
// two integrals needed for kernel-softened gravity (Price & Monaghan 2007, MNRAS 374, 1347):
//   enclosed mass   M(q) = 4 pi sigma_3 \int_0^q x^2 f(x) dx      (M(R) = 1 by normalisation)
//   force shape     g(q) = M(q)/q^2                               (= 1/q^2 for q >= R)
//   potential shape phi(q) = M(q)/q + 4 pi sigma_3 \int_q^R x f(x) dx   (= 1/q for q >= R)
// so that a softened point mass m has potential -G m phi(r/h)/h and acceleration magnitude
// G m g(r/h)/h^2 towards it, with g = -dphi/dq. Both are exactly Newtonian beyond the support.
#include <array>
#include <cstddef>
#include <utility>

namespace orbita::kernels {

// Ascending-power coefficients c_0 + c_1 q + ... + c_Deg q^Deg.
template <std::size_t Deg>
using Poly = std::array<double, Deg + 1>;

// Coefficients of a (b - q)^n, padded to degree Deg.
template <std::size_t Deg>
constexpr Poly<Deg> power_of_difference(double a, double b, std::size_t n) {
  Poly<Deg> c{};
  double binom = 1.0;  // C(n, k)
  for (std::size_t k = 0; k <= n; ++k) {
    double bp = 1.0;
    for (std::size_t i = 0; i < n - k; ++i) bp *= b;
    c[k] = a * binom * bp * ((k % 2 == 0) ? 1.0 : -1.0);
    binom = binom * static_cast<double>(n - k) / static_cast<double>(k + 1);
  }
  return c;
}

template <std::size_t A, std::size_t B>
constexpr Poly<A + B> multiply(const Poly<A>& x, const Poly<B>& y) {
  Poly<A + B> c{};
  for (std::size_t i = 0; i <= A; ++i)
    for (std::size_t j = 0; j <= B; ++j) c[i + j] += x[i] * y[j];
  return c;
}

template <std::size_t N>
constexpr std::array<double, N> add(const std::array<double, N>& x,
                                    const std::array<double, N>& y) {
  std::array<double, N> c{};
  for (std::size_t i = 0; i < N; ++i) c[i] = x[i] + y[i];
  return c;
}

template <std::size_t N>
constexpr double horner(const std::array<double, N>& c, double q) {
  double s = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) s = s * q + c[k];
  return s;
}

template <std::size_t Deg, std::size_t Pieces>
struct PiecewiseShape {
  std::array<double, Pieces> upper{};    // upper break of each piece; upper.back() = R
  std::array<Poly<Deg>, Pieces> coef{};  // f on piece p
  // Derived by finalise(): polynomials with the gravity integrals folded in, all already
  // multiplied by 4 pi sigma_3.
  std::array<double, Pieces> mass_const{};  // M(q) = mass_const[p] + K sum c_k q^{k+3}/(k+3)
  std::array<double, Pieces>
      outer_const{};  // K \int_q^R x f = outer_const[p] - K sum c_k q^{k+2}/(k+2)
  double k4pi_sigma3 = 0.0;

  constexpr double radius() const { return upper[Pieces - 1]; }

  constexpr std::size_t piece(double q) const {
    std::size_t p = 0;
    while (p + 1 < Pieces && q >= upper[p]) ++p;
    return p;
  }

  constexpr double f(double q) const {
    if (q >= radius()) return 0.0;
    return horner(coef[piece(q)], q);
  }

  // Without branches, as f_df below (the grad-h gravity loop vectorises over it).
  constexpr double df(double q) const {
    double s = 0.0;
    horner_derivative(
        q, s, 1, [this](double x, std::size_t k) { return coef_at(x, k); },
        std::make_index_sequence<Deg>{});
    return q < radius() ? s : 0.0;
  }

  // The coefficient c_k of the piece holding q, selected by comparisons rather than found by a
  // branch: f_df and df_over_q below use it, so that loops over neighbours vectorise (the pair
  // loops, hydro/density_sum.hpp and hydro/force_scratch.hpp). The same coefficients as
  // piece(q), so the same values as a lookup. The loops over pieces and powers are written as
  // fold expressions, unrolled by construction: a loop left inside a neighbour loop stops the
  // vectoriser.
  constexpr double coef_at(double q, std::size_t k) const {
    return select_coef(q, k, std::make_index_sequence<Pieces - 1>{});
  }
  // f and df/dq together, without branches (0 beyond the support).
  constexpr void f_df(double q, double& fv, double& dfv) const {
    double s = coef_at(q, Deg), d = 0.0;
    horner_f_df(q, s, d, std::make_index_sequence<Deg>{});
    const bool inside = q < radius();
    fv = inside ? s : 0.0;
    dfv = inside ? d : 0.0;
  }
  // (df/dq)/q, finite at q = 0 because every kernel has c_1 = 0 on its first piece
  // (checked in finalise): there sum_k k c_k q^(k-2), on later pieces df/q. Without branches,
  // as f_df (both forms are computed and one selected; 0 beyond the support).
  constexpr double df_over_q(double q) const {
    double s0 = 0.0;
    horner_derivative(
        q, s0, 2, [this](double, std::size_t k) { return coef[0][k]; },
        std::make_index_sequence<Deg - 1>{});
    double v = s0;
    if constexpr (Pieces > 1) {
      double d = 0.0;
      horner_derivative(
          q, d, 1, [this](double x, std::size_t k) { return coef_at(x, k); },
          std::make_index_sequence<Deg>{});
      v = q < upper[0] ? s0 : d / q;
    }
    return q < radius() ? v : 0.0;
  }

 private:
  template <std::size_t... P>
  constexpr double select_coef([[maybe_unused]] double q, std::size_t k,
                               std::index_sequence<P...>) const {
    double ck = coef[0][k];
    ((ck = q >= upper[P] ? coef[P + 1][k] : ck), ...);
    return ck;
  }
  // s = f, d = df/dq by Horner from c_Deg (already in s) down to c_0.
  template <std::size_t... N>
  constexpr void horner_f_df(double q, double& s, double& d, std::index_sequence<N...>) const {
    ((d = d * q + s, s = s * q + coef_at(q, Deg - 1 - N)), ...);
  }
  // The per-piece constant of the piece holding q (selected, as coef_at).
  template <std::size_t... P>
  constexpr double select_const_impl(const std::array<double, Pieces>& a, [[maybe_unused]] double q,
                                     std::index_sequence<P...>) const {
    double v = a[0];
    ((v = q >= upper[P] ? a[P + 1] : v), ...);
    return v;
  }
  constexpr double select_const(const std::array<double, Pieces>& a, double q) const {
    return select_const_impl(a, q, std::make_index_sequence<Pieces - 1>{});
  }
  // The gravity integrals' series by Horner from k = Deg down to 0, with the selected
  // coefficients: sum c_k q^k / (k + 3) (mass), -sum c_k q^k / ((k + 2)(k + 3)) (potential).
  template <std::size_t... N>
  constexpr double mass_series(double q, std::index_sequence<N...>) const {
    double s = 0.0;
    ((s = s * q + coef_at(q, Deg - N) / static_cast<double>(Deg - N + 3)), ...);
    return s;
  }
  template <std::size_t... N>
  constexpr double potential_series(double q, std::index_sequence<N...>) const {
    double s = 0.0;
    ((s = s * q - coef_at(q, Deg - N) / static_cast<double>((Deg - N + 2) * (Deg - N + 3))), ...);
    return s;
  }
  // acc = sum_{k = lo}^{Deg} k c(q, k) q^(k - lo), by Horner from k = Deg down to lo.
  template <class Coef, std::size_t... N>
  static constexpr void horner_derivative(double q, double& acc, std::size_t lo, Coef coef_k,
                                          std::index_sequence<N...>) {
    ((acc = Deg - N >= lo ? acc * q + static_cast<double>(Deg - N) * coef_k(q, Deg - N) : acc),
     ...);
  }

 public:
  // Softened-gravity force shape g(q) = M(q)/q^2.
  constexpr double grav_force(double q) const {
    if (q >= radius()) return 1.0 / (q * q);
    return grav_force_over_q(q) * q;
  }

  // g(q)/q, finite at q = 0: the acceleration is -G m (g/q) dx / h^3.
  constexpr double grav_force_over_q(double q) const {
    if (q >= radius()) return 1.0 / (q * q * q);
    const std::size_t p = piece(q);
    const auto& c = coef[p];
    double s = 0.0;  // sum c_k q^k/(k+3)
    for (std::size_t k = Deg + 1; k-- > 0;) s = s * q + c[k] / static_cast<double>(k + 3);
    const double poly = k4pi_sigma3 * s;
    return p == 0 ? poly : poly + mass_const[p] / (q * q * q);
  }

  // Potential shape phi(q): potential of a unit mass is -phi(r/h)/h.
  constexpr double grav_potential(double q) const {
    if (q >= radius()) return 1.0 / q;
    const std::size_t p = piece(q);
    const auto& c = coef[p];
    // M/q + outer = C/q + D + K sum c_k q^{k+2} [1/(k+3) - 1/(k+2)]
    double s = 0.0;
    for (std::size_t k = Deg + 1; k-- > 0;)
      s = s * q - c[k] / static_cast<double>((k + 2) * (k + 3));
    const double v = outer_const[p] + k4pi_sigma3 * s * q * q;
    return p == 0 ? v : v + mass_const[p] / q;
  }

  // d/dh of phi(r/h)/h is grav_dphidh(q)/h^2 with grav_dphidh = q g(q) - phi(q)
  // (zero beyond the support). Needed for the grad-h gravity term (Price & Monaghan 2007, eq. 26).
  // Without branches (the density pass sums it over neighbours in vector lanes): the same
  // arithmetic as q grav_force(q) - grav_potential(q), with the piece's coefficients and
  // constants selected. (grav_force and grav_potential keep their branches, for their scalar
  // callers.)
  constexpr double grav_dphidh(double q) const {
    const double poly = k4pi_sigma3 * mass_series(q, std::make_index_sequence<Deg + 1>{});
    const double mass = select_const(mass_const, q);
    const double g_over_q = q < upper[0] ? poly : poly + mass / (q * q * q);
    const double s = potential_series(q, std::make_index_sequence<Deg + 1>{});
    const double v = select_const(outer_const, q) + k4pi_sigma3 * s * q * q;
    const double phi = q < upper[0] ? v : v + mass / q;
    return q < radius() ? q * (g_over_q * q) - phi : 0.0;
  }
};

namespace detail {
template <std::size_t N>
constexpr double integral_poly(const std::array<double, N>& c, double q, std::size_t shift) {
  // sum c_k q^{k+shift}/(k+shift)
  double s = 0.0;
  for (std::size_t k = N; k-- > 0;) s = s * q + c[k] / static_cast<double>(k + shift);
  double qs = 1.0;
  for (std::size_t i = 0; i < shift; ++i) qs *= q;
  return s * qs;
}
}  // namespace detail

// Fills the gravity integration constants; sigma3 is the 3D normalisation of the shape.
// A shape whose first piece has a linear term (cusp at q = 0) is rejected at compile time.
template <std::size_t Deg, std::size_t Pieces>
constexpr PiecewiseShape<Deg, Pieces> finalise(PiecewiseShape<Deg, Pieces> s, double sigma3) {
  if (s.coef[0][1] != 0.0) throw "kernel shape must be smooth at q = 0";
  const double K = 4.0 * 3.14159265358979323846 * sigma3;
  s.k4pi_sigma3 = K;
  s.mass_const[0] = 0.0;
  for (std::size_t p = 1; p < Pieces; ++p) {
    const double b = s.upper[p - 1];
    s.mass_const[p] = s.mass_const[p - 1] + K * (detail::integral_poly(s.coef[p - 1], b, 3) -
                                                 detail::integral_poly(s.coef[p], b, 3));
  }
  s.outer_const[Pieces - 1] = K * detail::integral_poly(s.coef[Pieces - 1], s.radius(), 2);
  for (std::size_t p = Pieces - 1; p-- > 0;) {
    const double b = s.upper[p];
    s.outer_const[p] = s.outer_const[p + 1] + K * (detail::integral_poly(s.coef[p], b, 2) -
                                                   detail::integral_poly(s.coef[p + 1], b, 2));
  }
  return s;
}

}  // namespace orbita::kernels
