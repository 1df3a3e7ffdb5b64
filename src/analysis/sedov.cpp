// Sedov-Taylor similarity solution (equations in sedov.hpp).
#include "orbita/analysis/sedov.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "orbita/core/errors.hpp"

namespace orbita::analysis {

namespace {

using State = std::array<double, 3>;  // phi, psi, pi

// d(phi, psi, pi)/d eta from the three similarity equations, with D = a phi - eta,
// a = 2/(gamma+1), b = (gamma-1)/(gamma+1), k = (delta-1)/delta, delta = 2/(dim+2):
//   continuity  a psi phi' + D psi'              = -a (dim-1) psi phi / eta
//   momentum    D phi'               + b pi'/psi = -k phi
//   entropy              -gamma D psi'/psi + D pi'/pi = -2 k
// solved in closed form (the entropy row gives pi' from psi', the momentum row phi').
State derivative(double gamma, int dim, double eta, const State& y) {
  const double a = 2.0 / (gamma + 1.0), b = (gamma - 1.0) / (gamma + 1.0);
  const double delta = 2.0 / (dim + 2.0), k = (delta - 1.0) / delta;
  const double phi = y[0], psi = y[1], pi = y[2];
  const double D = a * phi - eta;
  // pi' = pi (gamma psi'/psi - 2k/D); phi' = (-k phi - b pi'/psi) / D. Continuity then is linear
  // in psi': a psi phi' + D psi' = rhs1.
  const double rhs1 = -a * (dim - 1) * psi * phi / eta;
  // phi' = c0 + c1 psi' with
  const double c0 = (-k * phi + b * pi * 2.0 * k / (D * psi)) / D;
  const double c1 = -b * pi * gamma / (psi * psi * D);
  const double dpsi = (rhs1 - a * psi * c0) / (D + a * psi * c1);
  const double dphi = c0 + c1 * dpsi;
  const double dpi = pi * (gamma * dpsi / psi - 2.0 * k / D);
  return {dphi, dpsi, dpi};
}

State axpy(const State& y, double h, const State& d) {
  return {y[0] + h * d[0], y[1] + h * d[1], y[2] + h * d[2]};
}

double shell_measure(int dim) {
  return dim == 1 ? 2.0 : dim == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi;
}

// Linear interpolation in a grid that decreases from v[0].
double interpolate(const std::vector<double>& eta, const std::vector<double>& v, double x) {
  if (x >= eta.front()) return v.front();
  if (x <= eta.back()) return v.back();
  std::size_t lo = 0, hi = eta.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (eta[mid] > x ? lo : hi) = mid;
  }
  const double w = (eta[lo] - x) / (eta[lo] - eta[hi]);
  return v[lo] + w * (v[hi] - v[lo]);
}

}  // namespace

SedovTaylor::SedovTaylor(double gamma, int dim, double energy, double rho0)
    : gamma_(gamma), energy_(energy), rho0_(rho0), dim_(dim) {
  if (!(gamma > 1.0) || dim < 1 || dim > 3 || !(energy > 0) || !(rho0 > 0))
    throw InputError("Sedov-Taylor solution: needs gamma > 1, dim 1..3, E > 0 and rho0 > 0");
  // RK4 in eta from the shock inwards; the profiles fall steeply towards the centre (psi ~
  // eta^(dim/(gamma-1))) while the pressure tends to a constant, so a uniform step of 1e-5 down
  // to eta = 1e-3 and the uniform-pressure core below it give the integral to ~1e-8.
  const int n = 99900;
  const double h = -1e-5;
  State y{1.0, 1.0, 1.0};
  double eta = 1.0;
  const double a = 2.0 / (gamma + 1.0);
  auto integrand = [&](double e, const State& s) {
    const double rho = (gamma + 1.0) / (gamma - 1.0) * s[1], u = a * s[0], P = a * s[2];
    return (0.5 * rho * u * u + P / (gamma - 1.0)) * std::pow(e, dim - 1);
  };
  double integral = 0, f_prev = integrand(eta, y);
  eta_.reserve(n + 1), phi_.reserve(n + 1), psi_.reserve(n + 1), pi_.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    eta_.push_back(eta), phi_.push_back(y[0]), psi_.push_back(y[1]), pi_.push_back(y[2]);
    if (i == n) break;
    const State k1 = derivative(gamma, dim, eta, y);
    const State k2 = derivative(gamma, dim, eta + 0.5 * h, axpy(y, 0.5 * h, k1));
    const State k3 = derivative(gamma, dim, eta + 0.5 * h, axpy(y, 0.5 * h, k2));
    const State k4 = derivative(gamma, dim, eta + h, axpy(y, h, k3));
    for (int c = 0; c < 3; ++c) y[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
    eta += h;
    const double f = integrand(eta, y);
    integral += 0.5 * (-h) * (f + f_prev);
    f_prev = f;
  }
  // Inside the last grid point the pressure is uniform and the density negligible: the thermal
  // energy of the core (1e-3 of the total in planar geometry, 1e-9 in spherical).
  integral += a * y[2] / (gamma - 1.0) * std::pow(eta, dim) / dim;
  const double delta = 2.0 / (dim + 2.0);
  xi0_ = std::pow(delta * delta * shell_measure(dim) * integral, -1.0 / (dim + 2.0));
}

double SedovTaylor::shock_radius(double t) const {
  return xi0_ * std::pow(energy_ * t * t / rho0_, 1.0 / (dim_ + 2.0));
}

Primitive SedovTaylor::sample(double r, double t) const {
  if (!(t > 0)) throw InputError("Sedov-Taylor solution: sampled at t <= 0");
  const double R = shock_radius(t);
  if (r >= R) return {rho0_, 0.0, 0.0};
  const double U = 2.0 * R / ((dim_ + 2.0) * t), eta = r / R;
  const double a = 2.0 / (gamma_ + 1.0);
  double phi, psi, pi;
  if (eta >= eta_.back()) {
    phi = interpolate(eta_, phi_, eta), psi = interpolate(eta_, psi_, eta);
    pi = interpolate(eta_, pi_, eta);
  } else {  // the central limits: u ~ r, rho ~ r^(dim/(gamma-1)), P uniform
    const double f = eta / eta_.back();
    phi = phi_.back() * f, psi = psi_.back() * std::pow(f, dim_ / (gamma_ - 1.0));
    pi = pi_.back();
  }
  const double rho = rho0_ * (gamma_ + 1.0) / (gamma_ - 1.0) * psi;
  return {rho, a * U * phi, a * rho0_ * U * U * pi};
}

}  // namespace orbita::analysis
