#pragma once
// Analytic mass models (G = 1, centred on the origin, the disc in the z = 0 plane): external
// potentials of a scene and the components of the galaxy initial conditions.
//   point_mass      Phi = -M / sqrt(r^2 + eps^2)
//   plummer         Phi = -M / sqrt(r^2 + a^2),  rho = 3M/(4 pi a^3) (1 + r^2/a^2)^(-5/2)
//   hernquist       Phi = -M / (r + a),          rho = M a / (2 pi r (r + a)^3)  (Hernquist 1990)
//   nfw             rho = rho_s / ((r/r_s)(1 + r/r_s)^2), r_s = r_vir / c, M(r_vir) = M_vir,
//                   Phi = -4 pi rho_s r_s^3 ln(1 + r/r_s) / r  (Navarro, Frenk & White 1996)
//   logarithmic     Phi = v0^2/2 ln(r_c^2 + R^2 + z^2/q^2)  (Binney & Tremaine 2008, eq. 2.71);
//                   q = 1 is the cored isothermal halo
//   miyamoto_nagai  Phi = -M / sqrt(R^2 + (a + sqrt(z^2 + b^2))^2)  (Miyamoto & Nagai 1975)
//   harmonic        Phi = nu^2 r^2 / 2  (the toy star's confinement)
#include <string>
#include <variant>
#include <vector>

#include "orbita/core/vec3.hpp"

namespace orbita::gravity {

struct PointMassModel {
  double mass = 1.0, softening = 0.0;
};
struct PlummerModel {
  double mass = 1.0, scale = 1.0;
};
struct HernquistModel {
  double mass = 1.0, scale = 1.0;
};
struct NfwModel {
  double virial_mass = 1.0, virial_radius = 1.0, concentration = 10.0;
  double scale() const { return virial_radius / concentration; }
  double rho_s() const;  // characteristic density
};
struct LogarithmicModel {
  double v0 = 1.0, core_radius = 1.0, flattening = 1.0;  // q
};
struct MiyamotoNagaiModel {
  double mass = 1.0, a = 1.0, b = 0.1;
};
struct HarmonicModel {
  double nu = 1.0;
};

using MassModel = std::variant<PointMassModel, PlummerModel, HernquistModel, NfwModel,
                               LogarithmicModel, MiyamotoNagaiModel, HarmonicModel>;

// The scene's name of a model ("hernquist", ...).
const char* model_name(const MassModel& m);

// Specific potential and acceleration at x.
double potential(const MassModel& m, const Vec3& x);
Vec3 acceleration(const MassModel& m, const Vec3& x);
// Density at x (0 for the point mass and the harmonic well, which have no density here).
double density(const MassModel& m, const Vec3& x);
// Circular speed in the plane z = 0 at cylindrical radius R: sqrt(R dPhi/dR).
double circular_velocity(const MassModel& m, double R);
// Mass inside radius r for the spherical models (Miyamoto-Nagai: its total mass; logarithmic:
// the mass that gives its circular speed, R v_c^2; harmonic: 0).
double enclosed_mass(const MassModel& m, double r);

// Several models added together.
struct CompositeModel {
  std::vector<MassModel> parts;
  bool empty() const { return parts.empty(); }
  double potential(const Vec3& x) const;
  Vec3 acceleration(const Vec3& x) const;
  double density(const Vec3& x) const;
  double circular_velocity(double R) const;  // sqrt(sum of the parts' v_c^2)
  double enclosed_mass(double r) const;
};

}  // namespace orbita::gravity
