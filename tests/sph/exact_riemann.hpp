#pragma once
// Exact solution of the Riemann problem for an ideal gas (Toro 2009, "Riemann Solvers and
// Numerical Methods for Fluid Dynamics", ch. 4): Newton iteration for the star pressure, then
// self-similar sampling. Written independently of the SPH code as the reference for the tests.
#include <cmath>

namespace orbita::sph::test {

struct Primitive {
  double rho, u, P;
};

class ExactRiemann {
 public:
  ExactRiemann(Primitive L, Primitive R, double gamma) : L_(L), R_(R), g_(gamma) {
    cL_ = std::sqrt(g_ * L.P / L.rho);
    cR_ = std::sqrt(g_ * R.P / R.rho);
    double p = 0.5 * (L.P + R.P);
    for (int it = 0; it < 100; ++it) {
      double fL, dL, fR, dR;
      f(p, L_, cL_, fL, dL);
      f(p, R_, cR_, fR, dR);
      const double pn = std::max(1e-12, p - (fL + fR + R.u - L.u) / (dL + dR));
      if (std::abs(pn - p) < 1e-14 * p) {
        p = pn;
        break;
      }
      p = pn;
    }
    double fL, dL, fR, dR;
    f(p, L_, cL_, fL, dL);
    f(p, R_, cR_, fR, dR);
    pstar_ = p;
    ustar_ = 0.5 * (L.u + R.u) + 0.5 * (fR - fL);
  }

  double p_star() const { return pstar_; }
  double u_star() const { return ustar_; }
  // Density behind a shock or rarefaction on side K.
  double rho_star(bool left) const {
    const Primitive& K = left ? L_ : R_;
    const double pr = pstar_ / K.P, gm = (g_ - 1) / (g_ + 1);
    if (pstar_ > K.P) return K.rho * (pr + gm) / (gm * pr + 1);
    return K.rho * std::pow(pr, 1.0 / g_);
  }
  // Shock speed on the right (for a right-moving shock).
  double right_shock_speed() const {
    const double pr = pstar_ / R_.P;
    return R_.u + cR_ * std::sqrt((g_ + 1) / (2 * g_) * pr + (g_ - 1) / (2 * g_));
  }

  // Solution at similarity coordinate xi = x/t.
  Primitive sample(double xi) const {
    const double g = g_;
    if (xi <= ustar_) {
      if (pstar_ > L_.P) {  // left shock
        const double pr = pstar_ / L_.P;
        const double S = L_.u - cL_ * std::sqrt((g + 1) / (2 * g) * pr + (g - 1) / (2 * g));
        return xi < S ? L_ : Primitive{rho_star(true), ustar_, pstar_};
      }
      const double head = L_.u - cL_;
      const double cs = cL_ * std::pow(pstar_ / L_.P, (g - 1) / (2 * g));
      const double tail = ustar_ - cs;
      if (xi < head) return L_;
      if (xi > tail) return {rho_star(true), ustar_, pstar_};
      const double c = 2 / (g + 1) * (cL_ + (g - 1) / 2 * (L_.u - xi));
      const double rho = L_.rho * std::pow(c / cL_, 2 / (g - 1));
      return {rho, 2 / (g + 1) * (cL_ + (g - 1) / 2 * L_.u + xi), L_.P * std::pow(c / cL_, 2 * g / (g - 1))};
    }
    if (pstar_ > R_.P) {  // right shock
      return xi > right_shock_speed() ? R_ : Primitive{rho_star(false), ustar_, pstar_};
    }
    const double head = R_.u + cR_;
    const double cs = cR_ * std::pow(pstar_ / R_.P, (g - 1) / (2 * g));
    const double tail = ustar_ + cs;
    if (xi > head) return R_;
    if (xi < tail) return {rho_star(false), ustar_, pstar_};
    const double c = 2 / (g + 1) * (cR_ - (g - 1) / 2 * (R_.u - xi));
    const double rho = R_.rho * std::pow(c / cR_, 2 / (g - 1));
    return {rho, 2 / (g + 1) * (-cR_ + (g - 1) / 2 * R_.u + xi), R_.P * std::pow(c / cR_, 2 * g / (g - 1))};
  }

 private:
  void f(double p, const Primitive& K, double cK, double& val, double& der) const {
    const double g = g_;
    if (p > K.P) {
      const double A = 2 / ((g + 1) * K.rho), B = (g - 1) / (g + 1) * K.P;
      const double s = std::sqrt(A / (p + B));
      val = (p - K.P) * s;
      der = s * (1 - 0.5 * (p - K.P) / (p + B));
    } else {
      const double pr = p / K.P;
      val = 2 * cK / (g - 1) * (std::pow(pr, (g - 1) / (2 * g)) - 1);
      der = 1 / (K.rho * cK) * std::pow(pr, -(g + 1) / (2 * g));
    }
  }
  Primitive L_, R_;
  double g_, cL_ = 0, cR_ = 0, pstar_ = 0, ustar_ = 0;
};

}  // namespace orbita::sph::test
