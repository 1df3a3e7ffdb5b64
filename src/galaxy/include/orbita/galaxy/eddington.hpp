#pragma once
// Isotropic equilibrium distribution function of a spherical tracer in a spherical total
// potential by Eddington's inversion (Binney & Tremaine 2008, eq. 4.46b), with G = 1. In terms of
// the relative potential Psi = -Phi and the relative energy eps = -E = Psi - v^2/2 > 0:
//   f(eps) = 1/(sqrt(8) pi^2) [ int_0^eps d2rho/dPsi2 dPsi / sqrt(eps - Psi)
//                               + (drho/dPsi)|_{Psi=0} / sqrt(eps) ],
// the form that needs only the second derivative of rho(Psi), taken analytically along r:
//   drho/dPsi = rho'/Psi',  d2rho/dPsi2 = (rho'' Psi' - rho' Psi'') / Psi'^3,
//   Psi' = -M(r)/r^2,  Psi'' = -4 pi rho_tot(r) + 2 M(r)/r^3,
// where M and rho_tot are those of the total mass; rho' and rho'' of the tracer are given or
// central differences in ln r of the tracer's density function.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "orbita/core/collisionless.hpp"
#include "orbita/galaxy/random.hpp"

namespace orbita::galaxy {

using RadialFunction = std::function<double(double)>;

// The spherical system: the tracer (the particles to make) and the total mass it moves in.
struct SphericalSystem {
  RadialFunction tracer_density;  // rho(r) of the tracer
  RadialFunction tracer_mass;     // its M(<r)
  // d rho/dr and d2 rho/dr2 of the tracer; empty: central differences in ln r (step 1e-3). The
  // analytic ones matter in a core, where rho'' Psi' - rho' Psi'' cancels to O(r^3) and the
  // differences' roundoff (1e-16 / h^2) would dominate inside ~1e-2 scale radii.
  RadialFunction tracer_drho, tracer_d2rho;
  RadialFunction total_mass;     // M_tot(<r) of everything (tracer included)
  RadialFunction total_density;  // rho_tot(r) = dM_tot/dr / (4 pi r^2)
  // Phi_tot(r); empty: -int_r^inf M_tot/r'^2 dr' on the table (with M_tot(r_max)/r_max beyond).
  RadialFunction potential;
};

// The table's radial range (log-spaced) and resolution.
struct EddingtonGrid {
  double r_min = 1e-4, r_max = 1e4;  // in the units of r (choose about 1e-4 .. 1e4 scale radii)
  int n_radii = 4000;                // radii for Psi(r) and d2rho/dPsi2
  int n_energies = 1000;             // energies where f is tabulated: Psi at as many radii
};

class EddingtonDf {
 public:
  EddingtonDf(const SphericalSystem& s, const EddingtonGrid& g);
  // f at relative energy eps = -E: 0 for eps <= 0, log-log interpolation on the table, a power
  // law beyond either end of it.
  double f(double eps) const;
  // Relative potential Psi(r) = -Phi(r) (interpolated on the table; r clamped to its range).
  double psi(double r) const;
  // The tabulated relative energies and f (increasing eps), for tests.
  const std::vector<double>& energies() const { return eps_; }
  const std::vector<double>& values() const { return f_; }
  // Number of tabulated f values that came out negative and were set to 0 (the tracer has no
  // isotropic equilibrium in that potential if this is not 0).
  int negative_values() const { return negatives_; }

 private:
  std::vector<double> lnr_, psi_;  // Psi on the radial grid (decreasing with r)
  std::vector<double> eps_, f_, lnf_, lneps_;
  int negatives_ = 0;
};

// Samples n tracer particles of total mass M_tracer(<r_trunc), each of mass M(<r_trunc)/n:
// radius by the inverse of M(<r)/M(<r_trunc), isotropic direction, speed from
// p(v) ∝ v^2 f(Psi(r) - v^2/2) on [0, sqrt(2 Psi)] by rejection (the envelope is the maximum on
// 48 points times 1.2). Positions come in antipodal pairs (particle 2k+1 at -x of particle 2k,
// with a velocity of its own): the centre of mass of the positions is then exactly the origin,
// where a heavy-tailed profile's sample mean would wander by ~r_rms/sqrt(n) (~0.06 a for a
// Hernquist sphere of 1e5 truncated at 100 a) and shift the inner profile in the centre-of-mass
// frame. Positions and velocities only; ids, softening and acceleration are left
// to the caller. Not shifted to the centre of mass (see frame.hpp).
CollisionlessParticles sample_spherical(const SphericalSystem& s, const EddingtonDf& df,
                                        std::size_t n, double r_trunc, Random& rng);

}  // namespace orbita::galaxy
