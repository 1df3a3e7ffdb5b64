#pragma once
// Initial conditions for the self-gravitating scenes (G = 1, 3D, open box).
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

// Evrard (1988, MNRAS 235, 911): a cold gas sphere rho = M / (2 pi R^2 r) at rest, u = u0 G M / R,
// gamma = 5/3. Particles: a uniform arrangement (a glass by default) in the unit ball stretched
// radially, r = R (r_u / R)^(3/2), which maps the uniform M(r_u) ∝ r_u^3 onto M(r) = M (r/R)^2.
struct EvrardParams {
  double n_particles = 10000, mass = 1.0, radius = 1.0, u0 = 0.05;
  LatticeType lattice = LatticeType::glass;  // [setup] lattice: the uniform arrangement stretched
};
InitialConditions evrard_setup(const EvrardParams& p, const SphOptions& o);

// Rotating isothermal cloud (Boss & Bodenheimer 1979 test; Bate, Bonnell & Price 1995): uniform
// sphere of mass M and radius R in solid-body rotation Omega, with an m = 2 density perturbation
// rho ∝ 1 + A cos(2 phi) (azimuthal displacement of a lattice). The sound speed and Omega are
// given as alpha = E_th/|E_grav| and beta = E_rot/|E_grav| (E_grav = 3 G M^2 / (5 R),
// E_th = (3/2) M cs^2, E_rot = (1/5) M R^2 Omega^2); the model sets the isothermal or barotropic
// [eos] cs from alpha.
struct CloudParams {
  double n_particles = 10000, mass = 1.0, radius = 1.0, alpha_thermal = 0.26, beta_rotation = 0.16,
         amplitude = 0.1;
};
double cloud_sound_speed(const CloudParams& p);
InitialConditions cloud_setup(const CloudParams& p, const SphOptions& o);

// Gas disc around the star (body 0, at the origin): Sigma ∝ R^-p on [r_in, r_out] with total mass
// disc_mass, locally isothermal c_s = c0 (R/r0)^-q, c0 = (H/R)_0 sqrt(G M_* / r0), so H =
// c_s/Omega_K. Vertical Gaussian with scale height H(R); azimuthal velocity in radial force balance
// v_phi^2 = G M_*/R - c_s^2 (p + q + 3/2) (pressure support of rho_mid ∝ R^-(p + 3/2 - q)).
// alpha_ss sets the artificial viscosity through alpha_ss ≈ alpha_AV <h>/(10 H) (Lodato & Price
// 2010, as documented by Phantom), with <h>/H measured at r0 on the initial particles.
struct DiscParams {
  double n_particles = 20000, disc_mass = 1e-3, r_in = 0.4, r_out = 2.5, p = 1.0,
         aspect_ratio = 0.05, r0 = 1.0, alpha_ss = 5e-3;
  std::uint64_t seed = 1;
};
// Returns the particles and sets o.eos (locally isothermal, cs, q, r0 from the params) and o.alpha.
InitialConditions disc_setup(const DiscParams& p, double star_mass, SphOptions& o);

}  // namespace orbita::sph
