#pragma once
// Exact solution of the Riemann problem for an ideal gas (Toro 2009, "Riemann Solvers and
// Numerical Methods for Fluid Dynamics", ch. 4): Newton iteration for the star pressure p*
// (eq. 4.5, f_L(p) + f_R(p) + u_R - u_L = 0 with the shock / rarefaction branches of eqs. 4.6-4.7),
// then self-similar sampling in xi = x / t (sec. 4.5). Written independently of the SPH code: it is
// the reference of the shock-tube tests and the line drawn by the renderer's profile plots.
namespace orbita::analysis {

struct Primitive {
  double rho, u, P;
};

class ExactRiemann {
 public:
  // Left and right states at t = 0 (interface at x = 0) and the adiabatic index. Throws
  // InputError for non-positive densities or pressures, or when the states generate vacuum.
  ExactRiemann(Primitive L, Primitive R, double gamma);

  double p_star() const { return pstar_; }
  double u_star() const { return ustar_; }
  // Density behind the shock or rarefaction on the left (true) or right side (Toro
  // eqs. 4.50, 4.53).
  double rho_star(bool left) const;
  // Speed of the right-moving shock (Toro eq. 4.59); meaningful when p* > P_R.
  double right_shock_speed() const;
  double gamma() const { return g_; }

  // Solution at similarity coordinate xi = x / t.
  Primitive sample(double xi) const;

 private:
  // f_K(p) and its derivative (Toro eqs. 4.6, 4.7, 4.37).
  void f(double p, const Primitive& K, double cK, double& val, double& der) const;
  Primitive L_, R_;
  double g_, cL_ = 0, cR_ = 0, pstar_ = 0, ustar_ = 0;
};

}  // namespace orbita::analysis
