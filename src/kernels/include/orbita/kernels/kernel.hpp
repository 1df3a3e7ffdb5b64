#pragma once
// W(r, h) and its derivatives for a kernel shape K in Dim dimensions:
//   W(r, h)   = sigma_d / h^d f(q),                     q = r/h
//   dW/dr     = sigma_d / h^{d+1} f'(q)
//   gradW     = (dW/dr) dx/r = sigma_d / h^{d+2} (f'(q)/q) dx     (dx = r_a - r_b)
//   dW/dh     = -sigma_d / h^{d+1} [d f(q) + q f'(q)]
// (Price 2012, J. Comp. Phys. 231, 759, eqs. 5 and 28.)
// Softened gravity (3D only, Price & Monaghan 2007): per unit G m,
//   potential  -phi(q)/h,   acceleration -(g(q)/q) dx / h^3,   d(phi/h)/dh = dphidh(q)/h^2.
namespace orbita::kernels {

template <int Dim>
constexpr double inverse_power(double hinv) {
  if constexpr (Dim == 1)
    return hinv;
  else if constexpr (Dim == 2)
    return hinv * hinv;
  else
    return hinv * hinv * hinv;
}

template <class K, int Dim>
struct Kernel {
  static_assert(Dim >= 1 && Dim <= 3, "SPH kernels are defined in 1, 2 and 3 dimensions");
  using Shape = K;
  static constexpr int dim = Dim;
  static constexpr double radius = K::radius;
  static constexpr double sigma = K::sigma[Dim - 1];

  static double W(double r, double h) {
    const double hi = 1.0 / h;
    return sigma * inverse_power<Dim>(hi) * K::f(r * hi);
  }
  static double dWdr(double r, double h) {
    const double hi = 1.0 / h;
    return sigma * inverse_power<Dim>(hi) * hi * K::df(r * hi);
  }
  // (1/r) dW/dr, finite at r = 0; gradW = grad_factor * dx.
  static double grad_factor(double r, double h) {
    const double hi = 1.0 / h;
    return sigma * inverse_power<Dim>(hi) * hi * hi * K::df_over_q(r * hi);
  }
  static double dWdh(double r, double h) {
    const double hi = 1.0 / h;
    const double q = r * hi;
    return -sigma * inverse_power<Dim>(hi) * hi * (Dim * K::f(q) + q * K::df(q));
  }
  // gradW for a separation vector (any type with scalar multiplication, e.g. Vec3).
  template <class V>
  static V gradW(const V& dx, double r, double h) {
    return dx * grad_factor(r, h);
  }
};

// Kernel-softened gravity of a unit mass (G = 1), 3D.
template <class K>
struct SoftenedGravity {
  static constexpr double radius = K::radius;
  // Potential at distance r: -phi(r/h)/h (exactly -1/r for r >= radius*h).
  static double potential(double r, double h) { return -K::grav_potential(r / h) / h; }
  // Magnitude of the attractive acceleration: g(r/h)/h^2 (exactly 1/r^2 beyond the support).
  static double force(double r, double h) {
    const double hi = 1.0 / h;
    return K::grav_force(r * hi) * hi * hi;
  }
  // force/r, finite at r = 0: acceleration of a particle at separation dx is -force_over_r * dx.
  static double force_over_r(double r, double h) {
    const double hi = 1.0 / h;
    return K::grav_force_over_q(r * hi) * hi * hi * hi;
  }
  // d/dh of phi(r/h)/h (the derivative of minus the potential with respect to h).
  static double dphidh(double r, double h) {
    const double hi = 1.0 / h;
    return K::grav_dphidh(r * hi) * hi * hi;
  }
};

}  // namespace orbita::kernels
