#pragma once
// The toy star (Monaghan & Price 2004): a 1D polytrope P = K rho^2 in the harmonic potential
// Phi = nu^2 x^2 / 2. Its oscillations are self-similar, v = A(t) x, rho = H(t) - C(t) x^2, with
//   dA/dt = 4 K C - nu^2 - A^2,   dC/dt = -3 A C,   dH/dt = -A H
// (from the Euler equations for gamma = 2; at small amplitude omega^2 = 3 nu^2). The equilibrium
// is A = 0, C = nu^2 / (4 K); continuity keeps the mass 4/3 H^(3/2) C^(-1/2), so H = H0
// (C/C0)^(1/3).
namespace orbita::analysis {

// Period of the finite-amplitude breathing mode that starts at A = A0 > 0 from the equilibrium
// C: the time between two upward crossings of A = 0 (RK4 with step 1e-4; NaN if none by t = 100).
double toy_star_period(double A0, double K, double nu);

// The self-similar state at time t >= 0 of the star that starts in equilibrium with radius R
// (rho = C0 (R^2 - x^2), C0 = nu^2 / (4 K)) and velocity v = A0 x: the scene's toy_star setup.
struct ToyStarState {
  double A = 0, C = 0, H = 0;
  double density(double x) const { return H > C * x * x ? H - C * x * x : 0.0; }
  double velocity(double x) const { return A * x; }
  double radius() const;  // sqrt(H / C): where the density vanishes
};
ToyStarState toy_star_state(double A0, double K, double nu, double R, double t);

}  // namespace orbita::analysis
