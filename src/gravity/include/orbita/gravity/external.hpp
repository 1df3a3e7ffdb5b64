#pragma once
// External potentials (G = 1), fixed in space:
//   point_mass: Phi = -M / sqrt(r^2 + eps^2)   (a Plummer-softened point mass at the origin)
//   harmonic:   Phi = nu^2 r^2 / 2             (the toy star's confinement, Monaghan & Price 2004)
namespace orbita::gravity {

enum class ExternalType { none, point_mass, harmonic };

struct ExternalPotential {
  ExternalType type = ExternalType::none;
  double mass = 1.0, softening = 0.0;  // point_mass
  double nu = 1.0;                     // harmonic

  // Adds the acceleration at (x, y, z) to (ax, ay, az).
  void accelerate(double x, double y, double z, double& ax, double& ay, double& az) const;
  // Potential energy of a mass m at (x, y, z).
  double energy(double m, double x, double y, double z) const;
};

}  // namespace orbita::gravity
