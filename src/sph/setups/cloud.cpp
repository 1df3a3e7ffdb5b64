// Rotating isothermal cloud (Boss & Bodenheimer 1979 style) initial conditions.
#include <cmath>
#include <numbers>

#include "ball_lattice.hpp"
#include "orbita/sph/gravity_setups.hpp"

namespace orbita::sph {

double cloud_sound_speed(const CloudParams& p) {
  // alpha = (3/2) M cs^2 / (3 M^2 / (5 R))  =>  cs^2 = (2/5) alpha M / R  (G = 1)
  return std::sqrt(0.4 * p.alpha_thermal * p.mass / p.radius);
}

InitialConditions cloud_setup(const CloudParams& p, const SphOptions& o) {
  const double R = p.radius;
  // beta = (1/5) M R^2 Omega^2 / (3 M^2 / (5 R))  =>  Omega^2 = 3 beta M / R^3
  const double omega = std::sqrt(3.0 * p.beta_rotation * p.mass / (R * R * R));
  const LatticePoints pts = ball_lattice(R, p.n_particles);
  InitialConditions ic;
  ic.dim = 3;
  ic.box = Box{{-100 * R, -100 * R, -100 * R}, {100 * R, 100 * R, 100 * R}, {false, false, false}};
  std::vector<std::size_t> in;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts.x[i] * pts.x[i] + pts.y[i] * pts.y[i] + pts.z[i] * pts.z[i] < R * R) in.push_back(i);
  GasState& g = ic.gas;
  g.resize(in.size());
  const double rho0 = p.mass / (4.0 / 3.0 * std::numbers::pi * R * R * R);
  const double cs = cloud_sound_speed(p);
  std::vector<double> rho(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const std::size_t i = in[k];
    // m = 2 mode: phi -> phi + (A/2) sin(2 phi) gives dphi'/dphi = 1 + A cos 2phi, i.e. to first
    // order rho ∝ 1 - A cos(2 phi'); the sign only rotates the bar.
    const double Rc = std::hypot(pts.x[i], pts.y[i]);
    const double ph0 = std::atan2(pts.y[i], pts.x[i]);
    const double ph = ph0 + 0.5 * p.amplitude * std::sin(2.0 * ph0);
    g.x[k] = Rc * std::cos(ph);
    g.y[k] = Rc * std::sin(ph);
    g.z[k] = pts.z[i];
    g.vx[k] = -omega * g.y[k];
    g.vy[k] = omega * g.x[k];
    g.m[k] = p.mass / static_cast<double>(in.size());
    g.u[k] = 1.5 * cs * cs;
    rho[k] = rho0 * (1.0 - p.amplitude * std::cos(2.0 * ph));
  }
  finish_particles(g, 3, o.eta, rho);
  return ic;
}

}  // namespace orbita::sph
