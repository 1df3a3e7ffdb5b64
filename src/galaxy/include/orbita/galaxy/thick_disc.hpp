#pragma once
// Midplane circular speed of an exponential disc with sech^2(z/z0) layers, rho(R, z) =
// Sigma(R) sech^2(z/z0) / (2 z0). The disc's Hankel transform (Binney & Tremaine 2008, eqs.
// 2.164a, 2.185) with the layer's vertical transform Z(b) = int_0^inf sech^2(u) e^{-b u} du
// (the potential of a layer of surface density Sigma J0(kR) is -2 pi G Sigma e^{-k|z|} / k;
// Kuijken & Gilmore 1989, MNRAS 239, 571) gives, with x = k R,
//   v_c^2(R, 0) = (G M / R) int_0^inf x J1(x) (1 + x^2 Rd^2/R^2)^(-3/2) Z(x z0 / R) dx,
// which is Freeman's (1970) thin-disc curve for z0 = 0. The thickness lowers the midplane
// speed by a few per cent inside ~2 R_d for z0 = 0.1 R_d.
#include <vector>

namespace orbita::galaxy {

class ThickDiscCurve {
 public:
  // Tables v_c^2 / v_c,thin^2 on 100 radii log-spaced from 1e-3 Rd to 10 Rd (the integral by
  // 8-point Gauss-Legendre panels of length pi in x, up to where the integrand's envelope is
  // below 1e-7 of the sum, averaging the last two partial sums of the alternating tail).
  // Beyond the table the ratio is held at its end values (at 10 Rd it differs from 1 by
  // O((z0/R)^2)). z0 = 0: the thin disc exactly.
  ThickDiscCurve(double Rd, double z0);
  // v_c^2 of the disc of mass M at R (the ratio by Catmull-Rom interpolation in ln R, so that
  // d v_c^2 / dR, for kappa, is continuous).
  double vc2(double M, double R) const;

 private:
  double Rd_, l0_ = 0, dl_ = 1;
  std::vector<double> ratio_;
};

// Z(b) = int_0^inf sech^2(u) e^{-b u} du (Z(0) = 1, ~1/b for large b), by Simpson's rule on
// 1000 intervals of [0, min(40, 50/b)] (the table of ThickDiscCurve holds it on 1200 values of b).
double sech2_transform(double b);
// J1(x): std::cyl_bessel_j below x = 20, Hankel's asymptotic expansion beyond (faster there).
double bessel_j1(double x);

}  // namespace orbita::galaxy
