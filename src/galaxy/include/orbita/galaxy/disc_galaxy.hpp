#pragma once
// Parameters of a disc galaxy in equilibrium, in the manner of MakeNewDisk (Springel, Di Matteo &
// Hernquist 2005, MNRAS 361, 776) and GalIC: an exponential stellar disc with sech^2 vertical
// structure, a gas disc of the same shape, a Hernquist (1990) bulge and a Hernquist or NFW dark
// halo, live (particles) or static (an external potential). G = 1; galactic units (kpc, 1e10
// Msun, 207.4 km/s) give the Milky-Way-like defaults.
#include <cstdint>

#include "orbita/galaxy/setup.hpp"
#include "orbita/gravity/mass_model.hpp"

namespace orbita::galaxy {

enum class HaloKind { live, static_potential };
enum class HaloProfile { hernquist, nfw };

struct DiscGalaxyParams {
  // Disc: Sigma(R) = M_d / (2 pi R_d^2) e^{-R/R_d}, rho ∝ Sigma sech^2(z / z0). M_d is stars +
  // gas; gas_fraction of it is gas.
  double disc_mass = 5.0, disc_scale_length = 3.0, disc_scale_height = 0.3;
  double gas_fraction = 0.1;
  double gas_scale_length = 3.0, gas_scale_height = 0.3;  // the scene reader: the disc's
  double gas_u = 0.005;   // specific internal energy (galactic units: ~1e4 K at mu = 0.6)
  double toomre_q = 1.5;  // stellar Q = sigma_R kappa / (3.36 G Sigma_stars)
  double bulge_mass = 1.0, bulge_scale = 0.6;  // Hernquist; mass 0: no bulge
  double bulge_truncation = 40.0;              // particles inside this many bulge scales
  HaloKind halo = HaloKind::live;
  HaloProfile halo_profile = HaloProfile::hernquist;
  double halo_mass = 100.0;      // Hernquist: total mass; NFW: virial mass
  double halo_scale = 30.0;      // Hernquist a
  double virial_radius = 200.0;  // NFW
  double concentration = 10.0;   // NFW
  // Halo particles inside this radius (0: 10 a for Hernquist, r_vir for NFW).
  double halo_truncation_radius = 0.0;
  // Particles: the total, split over the components present by these weights (normalised over
  // the components present: a static halo, no bulge or no gas drop out). The defaults put the
  // halo's particles ~8x heavier than the disc's.
  std::size_t n_particles = 100000;
  double weight_halo = 0.6, weight_disc = 0.25, weight_gas = 0.1, weight_bulge = 0.05;
  double softening_dark_matter = 0.2, softening_stars = 0.05;  // eps (kernel h)
  std::uint64_t seed = 1;

  double stellar_disc_mass() const { return disc_mass * (1.0 - gas_fraction); }
  double gas_mass() const { return disc_mass * gas_fraction; }
  double halo_truncation() const;
};

// The halo's and the bulge's mass models.
gravity::MassModel halo_model(const DiscGalaxyParams& p);
gravity::HernquistModel bulge_model(const DiscGalaxyParams& p);

// Particle numbers of each component (halo only when live; 0 for an absent component); they add
// up to n_particles.
struct ParticleSplit {
  std::size_t halo = 0, disc = 0, gas = 0, bulge = 0;
};
ParticleSplit split_particles(const DiscGalaxyParams& p);

// Throws InputError when the parameters cannot make a galaxy (the scene reader reports the keys).
void validate(const DiscGalaxyParams& p);

// The particles, in the centre-of-mass frame, ids 0..N-1 (gas, dark matter, stars: disc then
// bulge), each component sampled as disc_galaxy.cpp describes; a static halo goes to
// static_potential. Gas velocities use o.eos.gamma; o.eos.type is set to adiabatic when there is
// gas.
GalaxySetup make_disc_galaxy(const DiscGalaxyParams& p, sph::SphOptions& o);

}  // namespace orbita::galaxy
