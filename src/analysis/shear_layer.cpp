// Linear Kelvin-Helmholtz analysis: growth rate of a shear layer, sharp or smooth.
#include "orbita/analysis/shear_layer.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "orbita/core/errors.hpp"

namespace orbita::analysis {

namespace {
using cplx = std::complex<double>;

// Far-field decay rate kappa of exp(-kappa |y|) in a uniform medium moving at U:
//   kappa^2 = k^2 - (omega - k U)^2 / c^2,  Re kappa > 0.
cplx decay(double k, double U, double c, cplx w) {
  const cplx d = w - k * U;
  cplx kappa = std::sqrt(cplx(k * k) - d * d / (c * c));
  return kappa.real() < 0 ? -kappa : kappa;
}

double sound(const ShearLayer& s, double rho) {
  return std::sqrt(s.gamma * s.pressure / rho);
}

// Landau & Lifshitz (Fluid Mechanics, sec. 84, problem 1); Miles (1958, JFM 4, 538): continuity
// of displacement and pressure across the sheet gives
//   D(omega) = rho_1 (omega - k U_1)^2 / kappa_1 + rho_2 (omega - k U_2)^2 / kappa_2 = 0.
// As c -> infinity, kappa -> k and omega = k (rho_1 U_1 + rho_2 U_2)/(rho_1 + rho_2)
// +- i k |U_1 - U_2| sqrt(rho_1 rho_2)/(rho_1 + rho_2).
cplx sheet_residual(const ShearLayer& s, double k, cplx w) {
  const double c1 = sound(s, s.rho1), c2 = sound(s, s.rho2);
  const cplx d1 = w - k * s.v1, d2 = w - k * s.v2;
  return s.rho1 * d1 * d1 / decay(k, s.v1, c1, w) + s.rho2 * d2 * d2 / decay(k, s.v2, c2, w);
}

// Smooth layer: profile across one interface at y = 0 (medium 1 below), the kh_ramp shape.
struct Profile {
  double rho, U, dU;
};
Profile at(const ShearLayer& s, double y) {
  const double L = s.smoothing, dr = 0.5 * (s.rho1 - s.rho2), du = 0.5 * (s.v1 - s.v2);
  if (y < 0) {
    const double e = std::exp(y / L);
    return {s.rho1 - dr * e, s.v1 - du * e, -du * e / L};
  }
  const double e = std::exp(-y / L);
  return {s.rho2 + dr * e, s.v2 + du * e, -du * e / L};
}

// Linearised compressible Euler equations about the parallel flow U(y), rho(y), uniform P, for
// perturbations exp(i(kx - omega t)) with Omega = omega - k U (Blumen, Drazin & Billings 1975):
//   v' = -(k U'/Omega) v + i (Omega^2/c^2 - k^2) / (rho Omega) p,    p' = i Omega rho v,
// v the y-velocity and p the pressure perturbation. In a uniform region v, p ~ exp(+-kappa y).
void rhs(const ShearLayer& s, double k, cplx w, double y, const cplx in[2], cplx out[2]) {
  const Profile f = at(s, y);
  const cplx Om = w - k * f.U;
  const double c2 = s.gamma * s.pressure / f.rho;
  out[0] = -k * f.dU / Om * in[0] + cplx(0, 1) * (Om * Om / c2 - k * k) / (f.rho * Om) * in[1];
  out[1] = cplx(0, 1) * Om * f.rho * in[0];
}

// p/v at y = 0 integrated (RK4) from the far field at y0 (sign of y0 selects the side), starting
// on the solution decaying away from the layer.
cplx impedance(const ShearLayer& s, double k, cplx w, double y0) {
  const bool below = y0 < 0;
  const double rho = below ? s.rho1 : s.rho2, U = below ? s.v1 : s.v2;
  const cplx kappa = decay(k, U, sound(s, rho), w);
  // v ~ exp(kappa y) below (p = i Omega rho v / kappa), exp(-kappa y) above (minus sign).
  cplx y[2] = {1.0, (below ? 1.0 : -1.0) * cplx(0, 1) * (w - k * U) * rho / kappa};
  const int n = 2000;  // RK4 steps over 14 L: step L/140, error ~1e-9 in the rate
  const double dy = -y0 / n;
  double t = y0;
  for (int i = 0; i < n; ++i) {
    cplx k1[2], k2[2], k3[2], k4[2], tmp[2];
    rhs(s, k, w, t, y, k1);
    for (int j = 0; j < 2; ++j) tmp[j] = y[j] + 0.5 * dy * k1[j];
    rhs(s, k, w, t + 0.5 * dy, tmp, k2);
    for (int j = 0; j < 2; ++j) tmp[j] = y[j] + 0.5 * dy * k2[j];
    rhs(s, k, w, t + 0.5 * dy, tmp, k3);
    for (int j = 0; j < 2; ++j) tmp[j] = y[j] + dy * k3[j];
    rhs(s, k, w, t + dy, tmp, k4);
    for (int j = 0; j < 2; ++j) y[j] += dy / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    t += dy;
    const double scale = std::abs(y[0]) + std::abs(y[1]);  // keep the magnitudes finite
    y[0] /= scale;
    y[1] /= scale;
  }
  return y[1] / y[0];
}

cplx smooth_residual(const ShearLayer& s, double k, cplx w) {
  // Far field at 14 L (ramp e^-14 = 8e-7 of the jump) or more on each side, all divided by the
  // incompressible sheet's rho |dU| to make the residual dimensionless.
  const double Y = 14.0 * s.smoothing;
  return (impedance(s, k, w, -Y) - impedance(s, k, w, Y)) / (s.rho1 + s.rho2);
}

template <class F>
cplx newton(F&& f, cplx w) {
  for (int it = 0; it < 60; ++it) {
    const double dw = 1e-7 * std::abs(w);
    const cplx fw = f(w);
    const cplx step = fw / ((f(w + dw) - f(w - dw)) / (2.0 * dw));
    w -= step;
    if (std::abs(step) < 1e-12 * std::abs(w)) break;
  }
  return w;
}
}  // namespace

std::complex<double> shear_layer_frequency(const ShearLayer& s, double k) {
  if (!(s.rho1 > 0 && s.rho2 > 0 && s.pressure > 0 && s.gamma > 1 && k > 0 && s.smoothing >= 0))
    throw InputError("shear layer: densities, pressure, k must be positive, gamma > 1, L >= 0");
  const double rs = s.rho1 + s.rho2;
  const cplx w0(k * (s.rho1 * s.v1 + s.rho2 * s.v2) / rs,
                k * std::abs(s.v1 - s.v2) * std::sqrt(s.rho1 * s.rho2) / rs);
  cplx w = newton([&](cplx x) { return sheet_residual(s, k, x); }, w0);
  const bool sheet_ok = w.imag() > 0 && std::abs(sheet_residual(s, k, w)) < 1e-8 * rs * k * k;
  if (s.smoothing > 0) {
    // Continuation in L from the sheet root (a thin layer is close to the sheet): the growth
    // rate falls with k L, so step L up geometrically from k L = 0.01.
    if (!sheet_ok) w = w0;
    ShearLayer t = s;
    for (double L = 1e-2 / k; L < s.smoothing; L *= 2.0) {
      t.smoothing = L;
      w = newton([&](cplx x) { return smooth_residual(t, k, x); }, w);
    }
    w = newton([&](cplx x) { return smooth_residual(s, k, x); }, w);
    if (!(w.imag() > 0) || std::abs(smooth_residual(s, k, w)) > 1e-8 * std::abs(s.v1 - s.v2))
      throw RunError("shear layer: no growing mode found for this smooth profile");
    return w;
  }
  if (!sheet_ok) throw RunError("vortex sheet: no growing mode (stable at this Mach number)");
  return w;
}

}  // namespace orbita::analysis
