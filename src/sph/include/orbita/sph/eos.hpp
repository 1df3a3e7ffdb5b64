#pragma once
// Equations of state P(rho, u, position) and sound speed.
//   isothermal          P = cs^2 rho                                   (u not evolved)
//   adiabatic           P = (gamma - 1) rho u,  c = sqrt(gamma P / rho)
//   polytropic          P = K rho^gamma,        u = P / ((gamma - 1) rho)   (u follows rho)
//   barotropic          P = cs^2 rho [1 + (rho/rho_crit)^(gamma - 1)]   (isothermal below rho_crit,
//                       stiffening above; Bate, Bonnell & Price 1995 style)
//   locally_isothermal  P = cs(R)^2 rho, cs(R) = cs (R/r0)^(-q), R cylindrical radius
//                       (disc setups, e.g. Lodato & Price 2010)
#include <cmath>

namespace orbita::sph {

enum class EosType { isothermal, adiabatic, polytropic, barotropic, locally_isothermal };

struct Eos {
  EosType type = EosType::adiabatic;
  double gamma = 5.0 / 3.0;
  double K = 1.0;         // polytropic constant
  double cs = 1.0;        // isothermal sound speed (reference value for locally isothermal)
  double rho_crit = 1.0;  // barotropic transition density
  double q = 0.5;         // locally isothermal power-law index
  double r0 = 1.0;        // locally isothermal reference radius

  // Whether u is integrated with the energy equation (otherwise it follows from rho).
  bool evolves_u() const { return type == EosType::adiabatic; }

  struct Result {
    double P, c, u;  // pressure, sound speed, specific internal energy consistent with the EOS
  };
  Result evaluate(double rho, double u, double x, double y) const {
    switch (type) {
      case EosType::adiabatic: {
        const double P = (gamma - 1.0) * rho * u;
        return {P, std::sqrt(gamma * P / rho), u};
      }
      case EosType::polytropic: {
        const double P = K * std::pow(rho, gamma);
        return {P, std::sqrt(gamma * P / rho), P / ((gamma - 1.0) * rho)};
      }
      case EosType::barotropic: {
        const double f = 1.0 + std::pow(rho / rho_crit, gamma - 1.0);
        const double P = cs * cs * rho * f;
        // c^2 = dP/drho = cs^2 [1 + gamma (rho/rho_crit)^(gamma-1)]
        const double c2 = cs * cs * (1.0 + gamma * (f - 1.0));
        return {P, std::sqrt(c2), u};
      }
      case EosType::locally_isothermal: {
        const double R = std::sqrt(x * x + y * y);
        const double c = cs * std::pow(std::max(R, 1e-12 * r0) / r0, -q);
        return {c * c * rho, c, u};
      }
      case EosType::isothermal:
        break;
    }
    return {cs * cs * rho, cs, u};
  }
};

}  // namespace orbita::sph
