// Evrard (1988) collapse initial conditions.
#include <cmath>

#include "ball_lattice.hpp"
#include "orbita/sim/coupling/setups.hpp"

namespace orbita::sim::coupling {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

sph::InitialConditions evrard_setup(const EvrardParams& p, const sph::SphOptions& o) {
  // Lattice in the cube [-R, R]^3 sized so that about n points fall inside the ball (pi/6).
  const double R = p.radius;
  const sph::LatticePoints pts = ball_lattice(R, p.n);
  sph::InitialConditions ic;
  ic.dim = 3;
  ic.box = sph::Box{{-100 * R, -100 * R, -100 * R}, {100 * R, 100 * R, 100 * R}, {false, false, false}};
  std::vector<std::size_t> in;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r2 = pts.x[i] * pts.x[i] + pts.y[i] * pts.y[i] + pts.z[i] * pts.z[i];
    if (r2 < R * R) in.push_back(i);
  }
  sph::GasState& g = ic.gas;
  g.resize(in.size());
  std::vector<double> rho(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const std::size_t i = in[k];
    const double ru = std::sqrt(pts.x[i] * pts.x[i] + pts.y[i] * pts.y[i] + pts.z[i] * pts.z[i]);
    const double s = ru > 0 ? std::sqrt(ru / R) : 0.0;  // r/r_u = (r_u/R)^(1/2)
    g.x[k] = pts.x[i] * s;
    g.y[k] = pts.y[i] * s;
    g.z[k] = pts.z[i] * s;
    g.m[k] = p.mass / static_cast<double>(in.size());
    g.u[k] = p.u0 * p.mass / R;  // G = 1
    const double r = std::max(ru * s, 1e-3 * R);
    rho[k] = p.mass / (2.0 * kPi * R * R * r);
  }
  sph::finish_particles(g, 3, o.eta, rho);
  return ic;
}

}  // namespace orbita::sim::coupling
