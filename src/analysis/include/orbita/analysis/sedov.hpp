#pragma once
// The Sedov-Taylor point explosion (Sedov 1959; Taylor 1950): energy E released at the origin at
// t = 0 in a cold uniform gas of density rho0 and adiabatic index gamma, in dim = 1 (planar),
// 2 (cylindrical) or 3 (spherical) dimensions. The shock is at R(t) = xi0 (E t^2 /
// rho0)^(1/(dim+2)), moving at U = dR/dt = 2 R / ((dim + 2) t), and behind it the flow is
// self-similar in eta = r / R:
//   u = (2 U / (gamma + 1)) phi(eta),  rho = rho0 (gamma + 1)/(gamma - 1) psi(eta),
//   P = (2 rho0 U^2 / (gamma + 1)) pi(eta),
// phi = psi = pi = 1 at the shock (strong-shock jump conditions). The Euler equations become three
// ordinary differential equations in eta (continuity, momentum and the entropy of each fluid
// element), integrated here inwards from the shock with fourth-order Runge-Kutta; xi0 follows from
// the energy integral E = rho0 U^2 R^dim s_dim int_0^1 (rho u^2 / 2 + P / (gamma - 1)) ... d eta
// (s_dim = 2, 2 pi, 4 pi: the "volume" of the unit shell). Kamm & Timmes (2007, LA-UR-07-2849)
// tabulate xi0 = 1.15167 for gamma = 5/3 in 3D and 1.03275 for gamma = 1.4 (Taylor's 1.033).
#include <vector>

#include "orbita/analysis/riemann.hpp"

namespace orbita::analysis {

class SedovTaylor {
 public:
  // Throws InputError for gamma <= 1, dim outside 1..3 or non-positive E, rho0.
  SedovTaylor(double gamma, int dim, double energy = 1.0, double rho0 = 1.0);

  double xi0() const { return xi0_; }
  double shock_radius(double t) const;
  // rho, u (radial velocity) and P at radius r and time t > 0: the ambient cold gas beyond R(t).
  Primitive sample(double r, double t) const;

 private:
  double gamma_, energy_, rho0_, xi0_ = 0;
  int dim_;
  // The similarity profiles on a grid of eta from 1 (index 0) down to near 0.
  std::vector<double> eta_, phi_, psi_, pi_;
};

}  // namespace orbita::analysis
