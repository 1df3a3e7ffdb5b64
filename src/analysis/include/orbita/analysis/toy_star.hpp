#pragma once
// The toy star (Monaghan & Price 2004): a 1D polytrope P = K rho^2 in the harmonic potential
// Phi = nu^2 x^2 / 2. Its oscillations are self-similar, v = A(t) x, rho = H(t) - C(t) x^2, with
//   dA/dt = 4 K C - nu^2 - A^2,   dC/dt = -3 A C
// (from the Euler equations for gamma = 2; at small amplitude omega^2 = 3 nu^2). The equilibrium
// is A = 0, C = nu^2 / (4 K).
namespace orbita::analysis {

// Period of the finite-amplitude breathing mode that starts at A = A0 > 0 from the equilibrium
// C: the time between two upward crossings of A = 0 (RK4 with step 1e-4; NaN if none by t = 100).
double toy_star_period(double A0, double K, double nu);

}  // namespace orbita::analysis
