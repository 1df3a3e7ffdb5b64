#pragma once
// Initial conditions for the standard SPH tests. Each setup returns the particles, the box and
// the dimension; h starts at eta (m/rho)^(1/d) of the intended density. Equal-mass particles.
#include <functional>
#include <optional>

#include "orbita/core/collisionless.hpp"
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
  // Collisionless particles (galaxy setups, files): moved by gravity alone.
  CollisionlessParticles dark_matter, stars;
};

// Uniform periodic box of density rho and specific energy u.
struct UniformParams {
  int dim = 3;
  double n_particles = 4096, rho = 1.0, u = 1.0;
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
  double n_particles = 900;
  double rho_left = 1.0, P_left = 1.0, rho_right = 0.125, P_right = 0.1;
  int dim = 1;                                      // 1 (line) or 3 (tube)
  double width = 0.125;                             // tube cross-section side (dim = 3)
  LatticeType lattice = LatticeType::close_packed;  // dim = 3
};
InitialConditions sod_setup(const SodParams& p, const SphOptions& o);
InitialConditions sod_tube_setup(const SodParams& p, const SphOptions& o);

// Sedov-Taylor blast: energy E injected kernel-weighted into the particles near the centre of a
// periodic unit cube of density rho and pressure P (Rosswog & Price 2007 style).
struct SedovParams {
  double n_particles = 32768, energy = 1.0, rho = 1.0, pressure = 1e-5;
  LatticeType lattice = LatticeType::cubic;
};
InitialConditions sedov_setup(const SedovParams& p, const SphOptions& o);

// Monaghan & Price (2004) toy star in 1D: polytrope P = K rho^gamma in the potential nu^2 x^2/2,
// static profile rho^(gamma-1) = (gamma-1) nu^2 (R^2 - x^2) / (2 K gamma), perturbed by v = A x.
struct ToyStarParams {
  double n_particles = 200, radius = 1.0, amplitude = 0.05;
  double nu = 1.0;  // of the harmonic potential the star sits in
};
InitialConditions toy_star_setup(const ToyStarParams& p, const SphOptions& o);

// Kelvin-Helmholtz in 2D: rho = 2, vx = 0.5 in the band 0.25 < y < 0.75, rho = 1, vx = -0.5
// outside, P = 2.5, vy = A sin(4 pi x), periodic unit square. smoothing = 0: sharp interfaces
// (Robertson et al. 2010 without their ramp), equal-mass particles on two hexagonal lattices.
// smoothing = L > 0: the smooth exponential ramps of McNally, Lyra & Passy (2012, ApJS 201, 18,
// eqs. 1-4) of width L, on one hexagonal lattice with masses m_i = rho(y_i) dA, for which the
// linear growth rate is well defined (shear_layer_frequency).
struct KelvinHelmholtzParams {
  double n_particles = 16384, amplitude = 0.01, pressure = 2.5, smoothing = 0.0;
};
// McNally et al. ramp between the outside value `out` (y < 0.25 or y > 0.75) and the band
// value `in`, of width L: out - d e^{(y-1/4)/L} on [0, 1/4), in + d e^{(1/4-y)/L} on [1/4, 1/2),
// mirrored about y = 1/2, d = (out - in)/2; continuous with its first derivative.
double kh_ramp(double y, double out, double in, double L);
InitialConditions kelvin_helmholtz_setup(const KelvinHelmholtzParams& p, const SphOptions& o);

// Amplitude of the v_y mode of wavenumber k at interfaces y_lower, y_upper (McNally et al. 2012).
double kh_mode_amplitude(const GasState& g, double k, double y_lower, double y_upper);

// Gresho & Chan (1990) vortex in 2D: v_phi = 5r, 2 - 5r, 0 on r < 0.2, < 0.4, beyond, in
// pressure balance P = 5 + 12.5 r^2, 9 + 12.5 r^2 - 20 r + 4 ln(5 r), 3 + 4 ln 2.
struct GreshoParams {
  double n_particles = 4096;
  LatticeType lattice = LatticeType::close_packed;
};
InitialConditions gresho_setup(const GreshoParams& p, const SphOptions& o);

// Sphere of radius R about the origin with exactly round(n) points whose enclosed mass follows
// mass_fraction(r) = M(<r)/M(<R) (increasing, 0 at 0, 1 at R): a uniform arrangement (glass by
// default, relaxed with `glass`: set its kernel and eta to the run's) stretched radially, point k
// by distance placed at mass fraction (k + 1/2)/n (src/sph/setups/sphere.cpp). Equal masses M/n
// give the profile. The glass is relaxed in a periodic cube of 2.2 n points, then cut.
struct SphereParams {
  double radius = 1.0, n = 10000;
  LatticeType lattice = LatticeType::glass;
  GlassParams glass;  // used when lattice == glass
};
LatticePoints stretched_sphere(const SphereParams& p,
                               const std::function<double(double)>& mass_fraction);
// rho ~ r^-slope (slope < 3): mass fraction (r/R)^(3 - slope); slope = 1 is Evrard's sphere.
LatticePoints power_law_sphere(const SphereParams& p, double slope);

// Reads the key `lattice` = "cubic" | "close_packed" | "glass" of a [setup] section.
LatticeType read_lattice(Section& s, const char* fallback);

// What a setup may need from the rest of the scene.
struct SetupContext {
  std::optional<double> star_mass;    // mass of body 0 (the disc's star), if there are bodies
  std::optional<double> harmonic_nu;  // the [external] harmonic potential's nu, if any
};

enum class SetupType {
  uniform,
  sod,
  sedov,
  toy_star,
  kelvin_helmholtz,
  gresho,
  evrard,
  cloud,
  disc,
  // Made outside orbita::sph (src/galaxy, src/sim/setups): collisionless galaxies and files.
  hernquist_sphere,
  plummer_sphere,
  disc_galaxy,
  galaxy_merger,
  file
};
// Reads [setup] type (default "uniform").
SetupType read_setup_type(Section& setup);
// The setups meant to run with self-gravity or point masses (gravity_setups.hpp).
bool is_gravity_setup(SetupType t);

// Reads [setup] (its type and parameters: n_particles, ...) and makes the particles. Setups that
// fix part of the physics set it in `o`: the cloud's sound speed; the disc's locally isothermal
// EOS and viscosity.
InitialConditions make_initial_conditions(Section setup, SphOptions& o, const SetupContext& ctx);

// Sets ids 0..n-1, zero accelerations and h = eta (m_i/rho_i)^(1/d) with the given densities.
void finish_particles(GasState& g, int dim, double eta, const std::vector<double>& rho);

}  // namespace orbita::sph
