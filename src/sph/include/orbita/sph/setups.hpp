#pragma once
// Initial conditions for the standard SPH tests. Each setup returns the particles, the box and
// the dimension; h starts at eta (m/rho)^(1/d) of the intended density. Equal-mass particles.
#include "orbita/core/config.hpp"
#include "orbita/sph/box.hpp"
#include "orbita/sph/gas_state.hpp"
#include "orbita/sph/lattice.hpp"
#include "orbita/sph/options.hpp"

namespace orbita::sph {

struct InitialConditions {
  int dim = 3;
  Box box;
  GasState gas;
};

// Uniform periodic box of density rho and specific energy u.
struct UniformParams {
  int dim = 3;
  double n = 4096, rho = 1.0, u = 1.0;
  LatticeType lattice = LatticeType::close_packed;
  Box box{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {true, true, true}};
};
InitialConditions uniform_setup(const UniformParams& p, const SphOptions& o);

// Sod (1978) shock tube in 1D, periodic on [-1, 1): left state on [-1, 0), right on [0, 1)
// (the second interface at x = +-1 does not reach |x| < 0.5 before t = 0.2).
// dim = 3 (sod_tube_setup): the same problem in a tube [-1, 1) x [0, width)^2, periodic on
// every axis, each half filled with a lattice (close-packed by default) of about n rho_K /
// (rho_l + rho_r) particles, i.e. equal masses; n picks the nearest lattice.
struct SodParams {
  double n = 900;
  double rho_l = 1.0, P_l = 1.0, rho_r = 0.125, P_r = 0.1;
  int dim = 1;                                        // 1 (line) or 3 (tube)
  double width = 0.125;                               // tube cross-section side (dim = 3)
  LatticeType lattice = LatticeType::close_packed;    // dim = 3
};
InitialConditions sod_setup(const SodParams& p, const SphOptions& o);
InitialConditions sod_tube_setup(const SodParams& p, const SphOptions& o);

// Sedov-Taylor blast: energy E injected kernel-weighted into the particles near the centre of a
// periodic unit cube of density rho and pressure P (Rosswog & Price 2007 style).
struct SedovParams {
  double n = 32768, energy = 1.0, rho = 1.0, pressure = 1e-5;
  LatticeType lattice = LatticeType::cubic;
};
InitialConditions sedov_setup(const SedovParams& p, const SphOptions& o);

// Monaghan & Price (2004) toy star in 1D: polytrope P = K rho^gamma in the potential nu^2 x^2/2,
// static profile rho^(gamma-1) = (gamma-1) nu^2 (R^2 - x^2) / (2 K gamma), perturbed by v = A x.
struct ToyStarParams {
  double n = 200, radius = 1.0, amplitude = 0.05;
};
InitialConditions toy_star_setup(const ToyStarParams& p, const SphOptions& o);

// Kelvin-Helmholtz in 2D (Robertson et al. 2010 smoothed shear layer): rho = 2, vx = 0.5 in
// 0.25 < y < 0.75, rho = 1, vx = -0.5 outside, P = 2.5, vy = A sin(4 pi x).
struct KelvinHelmholtzParams {
  double n = 16384, amplitude = 0.01, pressure = 2.5;
};
InitialConditions kelvin_helmholtz_setup(const KelvinHelmholtzParams& p, const SphOptions& o);

// Gresho & Chan (1990) vortex in 2D: v_phi = 5r, 2 - 5r, 0 on r < 0.2, < 0.4, beyond, in
// pressure balance P = 5 + 12.5 r^2, 9 + 12.5 r^2 - 20 r + 4 ln(5 r), 3 + 4 ln 2.
struct GreshoParams {
  double n = 4096;
  LatticeType lattice = LatticeType::close_packed;
};
InitialConditions gresho_setup(const GreshoParams& p, const SphOptions& o);

// Reads [setup] type = "uniform" | "sod" | "sedov" | "toy_star" | "kelvin_helmholtz" | "gresho"
// and its parameters (n_particles, ...).
InitialConditions make_initial_conditions(Section setup, const SphOptions& o);

// Sets ids 0..n-1, zero accelerations and h = eta (m_i/rho_i)^(1/d) with the given densities.
void finish_particles(GasState& g, int dim, double eta, const std::vector<double>& rho);

}  // namespace orbita::sph
