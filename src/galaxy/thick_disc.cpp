#include "orbita/galaxy/thick_disc.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "orbita/galaxy/disc_model.hpp"

namespace orbita::galaxy {

namespace {

// Z(b) on ln b in [ln 1e-6, ln 1e6], linear in ln b (error ~2e-5); 1 - b ln 2 and 1/b outside.
class Sech2Table {
 public:
  Sech2Table() : z_(kN) {
    for (int i = 0; i < kN; ++i) z_[i] = sech2_transform(std::exp(kLo + i * step()));
  }
  double operator()(double b) const {
    const double x = (std::log(std::max(b, 1e-300)) - kLo) / step();
    if (x <= 0) return 1 - b * std::numbers::ln2;
    if (x >= kN - 1) return 1 / b;
    const int i = static_cast<int>(x);
    return z_[i] + (x - i) * (z_[i + 1] - z_[i]);
  }

 private:
  static constexpr int kN = 1200;
  static constexpr double kLo = -13.815510557964274, kHi = 13.815510557964274;  // ln 1e-+6
  static double step() { return (kHi - kLo) / (kN - 1); }
  std::vector<double> z_;
};

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 4> kGx{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                    0.9602898564975363};
constexpr std::array<double, 4> kGw{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                    0.1012285362903763};

// int_0^inf x J1(x) (1 + x^2 c^2)^(-3/2) Z(x s) dx with c = Rd/R, s = z0/R (header).
double integral(double c, double s, const Sech2Table& Z) {
  const auto f = [&](double x) {
    const double w = 1 + x * x * c * c;
    return x * bessel_j1(x) / (w * std::sqrt(w)) * Z(x * s);
  };
  const auto panel = [&](double a, double b) {
    const double m = 0.5 * (a + b), h = 0.5 * (b - a);
    double p = 0;
    for (int j = 0; j < 4; ++j) p += kGw[j] * (f(m - h * kGx[j]) + f(m + h * kGx[j]));
    return h * p;
  };
  // Panels growing geometrically from 0.25 min(1, 1/c) (the integrand varies on x ~ 1/c = R/Rd
  // when R << Rd) up to length pi, then of length pi.
  double sum = 0, prev = 0, a = 0, w = 0.25 * std::min(1.0, 1 / c);
  for (int k = 0; k < 20000; ++k) {
    const double b = a + w;
    prev = sum;
    sum += panel(a, b);
    a = b;
    w = std::min(std::numbers::pi, 1.5 * w);
    // Envelope of the rest: x sqrt(2/(pi x)) (1 + x^2 c^2)^(-3/2) Z(x s).
    const double env =
        std::sqrt(2 * a / std::numbers::pi) * std::pow(1 + a * a * c * c, -1.5) * Z(a * s);
    if (w == std::numbers::pi && a > 4 * std::numbers::pi && env < 1e-7 * std::abs(sum)) break;
  }
  return 0.5 * (sum + prev);
}

}  // namespace

// J1(x): std::cyl_bessel_j below x = 20, beyond Hankel's asymptotic expansion (Abramowitz &
// Stegun 9.2.5, 9.2.9-10) to 1/x^4 in P and 1/x^5 in Q, relative error < 1e-9 there.
double bessel_j1(double x) {
  if (x < 20) return std::cyl_bessel_j(1.0, x);
  const double y = 1 / (8 * x), y2 = y * y;  // mu = 4: (mu-1)(mu-9)... over (8x)^k k!
  const double P = 1 + 15.0 / 2 * y2 - 14175.0 / 24 * y2 * y2;
  const double Q = y * (3 - 315.0 / 6 * y2 + 1091475.0 / 120 * y2 * y2);
  const double chi = x - 0.75 * std::numbers::pi;
  return std::sqrt(2 / (std::numbers::pi * x)) * (P * std::cos(chi) - Q * std::sin(chi));
}

double sech2_transform(double b) {
  const double U = std::min(40.0, 50.0 / std::max(b, 1e-12));
  constexpr int n = 1000;
  const double h = U / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double u = i * h, sech = 1 / std::cosh(u);
    s += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * sech * sech * std::exp(-b * u);
  }
  return s * h / 3;
}

ThickDiscCurve::ThickDiscCurve(double Rd, double z0) : Rd_(Rd) {
  constexpr int n = 100;
  l0_ = std::log(1e-3 * Rd);
  dl_ = (std::log(10 * Rd) - l0_) / (n - 1);
  ratio_.assign(n, 1.0);
  if (!(z0 > 0)) return;
  const Sech2Table Z;
  for (int i = 0; i < n; ++i) {
    const double R = std::exp(l0_ + i * dl_);
    ratio_[i] = integral(Rd / R, z0 / R, Z) / (exponential_disc_vc2(1.0, Rd, R) * R);
  }
}

double ThickDiscCurve::vc2(double M, double R) const {
  const int n = static_cast<int>(ratio_.size());
  const double x = std::clamp((std::log(std::max(R, 1e-300)) - l0_) / dl_, 0.0, n - 1.0);
  const int i = std::min(static_cast<int>(x), n - 2);
  const double t = x - i;
  const auto at = [&](int k) { return ratio_[std::clamp(k, 0, n - 1)]; };
  // Catmull-Rom between nodes i and i + 1.
  const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  const double r =
      p1 +
      0.5 * t * (p2 - p0 + t * (2 * p0 - 5 * p1 + 4 * p2 - p3 + t * (3 * (p1 - p2) + p3 - p0)));
  return r * exponential_disc_vc2(M, Rd_, R);
}

}  // namespace orbita::galaxy
