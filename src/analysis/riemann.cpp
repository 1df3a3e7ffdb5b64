#include "orbita/analysis/riemann.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"

namespace orbita::analysis {

ExactRiemann::ExactRiemann(Primitive L, Primitive R, double gamma) : L_(L), R_(R), g_(gamma) {
  if (!(L.rho > 0 && R.rho > 0 && L.P > 0 && R.P > 0))
    throw InputError("exact Riemann solver: densities and pressures must be positive");
  if (!(gamma > 1)) throw InputError("exact Riemann solver: gamma must exceed 1");
  cL_ = std::sqrt(g_ * L.P / L.rho);
  cR_ = std::sqrt(g_ * R.P / R.rho);
  // Pressure positivity condition (Toro eq. 4.40): otherwise the rarefactions open a vacuum.
  if (2 * (cL_ + cR_) / (g_ - 1) <= R.u - L.u)
    throw InputError("exact Riemann solver: the states generate vacuum");
  double p = 0.5 * (L.P + R.P);
  for (int it = 0; it < 100; ++it) {
    double fL, dL, fR, dR;
    f(p, L_, cL_, fL, dL);
    f(p, R_, cR_, fR, dR);
    const double pn = std::max(1e-12 * std::min(L.P, R.P), p - (fL + fR + R.u - L.u) / (dL + dR));
    const bool done = std::abs(pn - p) < 1e-14 * p;
    p = pn;
    if (done) break;
  }
  double fL, dL, fR, dR;
  f(p, L_, cL_, fL, dL);
  f(p, R_, cR_, fR, dR);
  pstar_ = p;
  ustar_ = 0.5 * (L.u + R.u) + 0.5 * (fR - fL);  // Toro eq. 4.9
}

double ExactRiemann::rho_star(bool left) const {
  const Primitive& K = left ? L_ : R_;
  const double pr = pstar_ / K.P, gm = (g_ - 1) / (g_ + 1);
  if (pstar_ > K.P) return K.rho * (pr + gm) / (gm * pr + 1);
  return K.rho * std::pow(pr, 1.0 / g_);
}

double ExactRiemann::right_shock_speed() const {
  const double pr = pstar_ / R_.P;
  return R_.u + cR_ * std::sqrt((g_ + 1) / (2 * g_) * pr + (g_ - 1) / (2 * g_));
}

Primitive ExactRiemann::sample(double xi) const {
  const double g = g_;
  if (xi <= ustar_) {
    if (pstar_ > L_.P) {  // left shock
      const double pr = pstar_ / L_.P;
      const double S = L_.u - cL_ * std::sqrt((g + 1) / (2 * g) * pr + (g - 1) / (2 * g));
      return xi < S ? L_ : Primitive{rho_star(true), ustar_, pstar_};
    }
    const double head = L_.u - cL_;  // left rarefaction fan (Toro eq. 4.56)
    const double cs = cL_ * std::pow(pstar_ / L_.P, (g - 1) / (2 * g));
    const double tail = ustar_ - cs;
    if (xi < head) return L_;
    if (xi > tail) return {rho_star(true), ustar_, pstar_};
    const double c = 2 / (g + 1) * (cL_ + (g - 1) / 2 * (L_.u - xi));
    const double rho = L_.rho * std::pow(c / cL_, 2 / (g - 1));
    return {rho, 2 / (g + 1) * (cL_ + (g - 1) / 2 * L_.u + xi),
            L_.P * std::pow(c / cL_, 2 * g / (g - 1))};
  }
  if (pstar_ > R_.P)  // right shock
    return xi > right_shock_speed() ? R_ : Primitive{rho_star(false), ustar_, pstar_};
  const double head = R_.u + cR_;  // right rarefaction fan (Toro eq. 4.63)
  const double cs = cR_ * std::pow(pstar_ / R_.P, (g - 1) / (2 * g));
  const double tail = ustar_ + cs;
  if (xi > head) return R_;
  if (xi < tail) return {rho_star(false), ustar_, pstar_};
  const double c = 2 / (g + 1) * (cR_ - (g - 1) / 2 * (R_.u - xi));
  const double rho = R_.rho * std::pow(c / cR_, 2 / (g - 1));
  return {rho, 2 / (g + 1) * (-cR_ + (g - 1) / 2 * R_.u + xi),
          R_.P * std::pow(c / cR_, 2 * g / (g - 1))};
}

void ExactRiemann::f(double p, const Primitive& K, double cK, double& val, double& der) const {
  const double g = g_;
  if (p > K.P) {  // shock branch
    const double A = 2 / ((g + 1) * K.rho), B = (g - 1) / (g + 1) * K.P;
    const double s = std::sqrt(A / (p + B));
    val = (p - K.P) * s;
    der = s * (1 - 0.5 * (p - K.P) / (p + B));
  } else {  // rarefaction branch
    const double pr = p / K.P;
    val = 2 * cK / (g - 1) * (std::pow(pr, (g - 1) / (2 * g)) - 1);
    der = 1 / (K.rho * cK) * std::pow(pr, -(g + 1) / (2 * g));
  }
}

}  // namespace orbita::analysis
