#pragma once
// Radial profiles of the spherical models and the exponential disc, as functions of r (G = 1),
// and the closed-form distribution functions the Eddington inversion is checked against.
#include <vector>

#include "orbita/galaxy/eddington.hpp"
#include "orbita/gravity/mass_model.hpp"

namespace orbita::galaxy {

// rho(r) and M(<r) of a spherical mass model (gravity::density, gravity::enclosed_mass on the
// x axis).
RadialFunction model_density(const gravity::MassModel& m);
RadialFunction model_mass(const gravity::MassModel& m);
// d rho/dr and d2 rho/dr2 of the Plummer, Hernquist and NFW models from their logarithmic
// slopes (rho' = rho L1, rho'' = rho (L1^2 + L1')); empty functions for the others.
RadialFunction model_drho(const gravity::MassModel& m);
RadialFunction model_d2rho(const gravity::MassModel& m);

// The exponential disc of mass M and scale length Rd spherically averaged as in MakeNewDisk
// (Springel, Di Matteo & Hernquist 2005): its cylindrical mass M(<R) = M [1 - (1 + R/Rd) e^{-R/Rd}]
// taken as the mass inside the sphere r = R, density dM/dr / (4 pi r^2).
double exponential_disc_mass(double M, double Rd, double r);
double exponential_disc_spherical_density(double M, double Rd, double r);

// A tracer model in a total made of itself plus `others` (spherical models) plus spherically
// averaged exponential discs {mass, scale length}; the potential is integrated from M_tot.
struct DiscMass {
  double mass = 0, scale_length = 1;
};
SphericalSystem composite_system(const gravity::MassModel& tracer,
                                 const std::vector<gravity::MassModel>& others,
                                 const std::vector<DiscMass>& discs);
// The tracer alone (self-consistent): the model's own analytic potential.
SphericalSystem self_consistent_system(const gravity::MassModel& tracer);

// Hernquist (1990, ApJ 356, 359, eq. 17) isotropic DF at relative energy eps = -E:
//   q = sqrt(eps a / M), v_g = sqrt(M / a),
//   f = M / (8 sqrt(2) pi^3 a^3 v_g^3) (1 - q^2)^(-5/2)
//       [3 asin q + q (1 - q^2)^(1/2) (1 - 2 q^2) (8 q^4 - 8 q^2 - 3)].
double hernquist_df(double eps, double M, double a);
// Plummer's DF (Binney & Tremaine 2008, eq. 4.83): f = 24 sqrt(2) a^2 / (7 pi^3 M^4) eps^(7/2).
double plummer_df(double eps, double M, double a);

}  // namespace orbita::galaxy
