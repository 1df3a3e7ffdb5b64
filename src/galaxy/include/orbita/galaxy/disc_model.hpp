#pragma once
// The analytic disc galaxy: circular speeds of the components and the disc's velocity moments
// from the epicyclic approximation and the Jeans equations (Binney & Tremaine 2008, sec. 3.2.3,
// 4.8), as MakeNewDisk (Springel et al. 2005, sec. 2.3) sets them. G = 1.
#include "orbita/galaxy/disc_galaxy.hpp"
#include "orbita/galaxy/thick_disc.hpp"

namespace orbita::galaxy {

// Razor-thin exponential disc (Freeman 1970, ApJ 160, 811; B&T eq. 2.165):
//   v_c^2 = 4 pi G Sigma_0 R_d y^2 [I0(y) K0(y) - I1(y) K1(y)],  y = R / (2 R_d).
double exponential_disc_vc2(double M, double Rd, double R);
// Sigma(R) = M / (2 pi Rd^2) e^{-R/Rd}.
double exponential_surface_density(double M, double Rd, double R);

// The galaxy's parameters with the midplane curves of its two discs (thick_disc.hpp: the sech^2
// layers lower the thin-disc speed by a few per cent inside ~2 R_d).
struct GalaxyModel {
  explicit GalaxyModel(const DiscGalaxyParams& params);
  DiscGalaxyParams p;
  ThickDiscCurve stars, gas;
};

// Circular speed^2 of each component at R in the midplane (the halo, live or static, is always
// part of the potential); the discs with their thickness.
struct CircularSpeeds2 {
  double stars = 0, gas = 0, bulge = 0, halo = 0;
  double total() const { return stars + gas + bulge + halo; }
};
CircularSpeeds2 circular_speeds2(const GalaxyModel& m, double R);
double total_vc2(const GalaxyModel& m, double R);

// Epicyclic frequency kappa^2 = R d(Omega^2)/dR + 4 Omega^2 = (1/R) d(v_c^2)/dR + 2 v_c^2/R^2
// (B&T eq. 3.80) of the total midplane v_c (thick discs), the derivative by central differences.
double kappa(const GalaxyModel& m, double R);

// The stellar disc's velocity moments at R:
//   sigma_R   = Q 3.36 G Sigma_stars / kappa                    (Toomre 1964; B&T eq. 6.71)
//   sigma_z^2 = pi G Sigma_disc z0                               (isothermal sech^2 sheet, Spitzer
//                                                                 1942; Sigma_disc = stars + gas)
//   sigma_phi^2 = sigma_R^2 kappa^2 / (4 Omega^2)                (epicyclic, B&T eq. 4.237)
//   mean v_phi^2 = v_c^2 + sigma_R^2 (1 - kappa^2/(4 Omega^2) + dln(Sigma sigma_R^2)/dln R)
//                                                                (asymmetric drift, B&T eq. 4.228,
//                                                                 no sigma_Rz term), floored at 0.
struct DiscMoments {
  double sigma_R = 0, sigma_z = 0, sigma_phi = 0, mean_vphi = 0;
};
DiscMoments stellar_moments(const GalaxyModel& m, double R);

// Gas on circular orbits with the pressure gradient: v_phi^2 = v_c^2 + (R/rho) dP/dR with
// P = (gamma - 1) rho u, u constant and rho ∝ e^{-R/R_g}: v_c^2 - (gamma - 1) u R / R_g, floored at
// 0.
double gas_vphi(const GalaxyModel& m, double R, double gamma);

}  // namespace orbita::galaxy
