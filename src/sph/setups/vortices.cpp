// Two-dimensional shear and vortex tests: Kelvin-Helmholtz and the Gresho-Chan vortex.
#include <cmath>
#include <numbers>

#include "orbita/core/errors.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

namespace {
void require_adiabatic(const SphOptions& o, const char* name) {
  if (o.eos.type != EosType::adiabatic)
    throw InputError(std::string(name) + " setup needs an adiabatic EOS");
}
void append(GasState& g, const LatticePoints& p, double m) {
  const std::size_t n0 = g.size();
  g.resize(n0 + p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    g.x[n0 + i] = p.x[i];
    g.y[n0 + i] = p.y[i];
    g.m[n0 + i] = m;
  }
}
}  // namespace

double kh_ramp(double y, double out, double in, double L) {
  const double d = 0.5 * (out - in);
  const double z = y < 0.5 ? y : 1.0 - y;  // mirror about y = 1/2
  return z < 0.25 ? out - d * std::exp((z - 0.25) / L) : in + d * std::exp((0.25 - z) / L);
}

namespace {
// McNally et al. (2012): one hexagonal lattice over the box, masses following the ramp.
void smooth_kelvin_helmholtz(const KelvinHelmholtzParams& p, GasState& g,
                             std::vector<double>& rho) {
  const LatticePoints pts =
      make_lattice(LatticeType::close_packed, 2, {0, 0, 0}, {1, 1, 0}, p.n_particles);
  const double dA = 1.0 / static_cast<double>(pts.size());
  append(g, pts, 0.0);
  rho.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    rho[i] = kh_ramp(g.y[i], 1.0, 2.0, p.smoothing);
    g.m[i] = rho[i] * dA;
    g.vx[i] = kh_ramp(g.y[i], -0.5, 0.5, p.smoothing);
  }
}
}  // namespace

InitialConditions kelvin_helmholtz_setup(const KelvinHelmholtzParams& p, const SphOptions& o) {
  require_adiabatic(o, "kelvin_helmholtz");
  if (p.smoothing < 0) throw InputError("kelvin_helmholtz setup: smoothing must be >= 0");
  InitialConditions ic;
  ic.dim = 2;
  ic.box = Box{{0, 0, 0}, {1, 1, 0}, {true, true, false}};
  GasState& g = ic.gas;
  std::vector<double> rho;
  if (p.smoothing > 0) {
    smooth_kelvin_helmholtz(p, g, rho);
  } else {
    // Equal masses: the dense band (rho = 2, half the area) holds 2/3 of the particles.
    const double n_band = p.n_particles * 2.0 / 3.0, n_out = p.n_particles / 3.0;
    const LatticePoints band =
        make_lattice(LatticeType::close_packed, 2, {0, 0.25, 0}, {1, 0.75, 0}, n_band);
    append(g, band, 2.0 * 0.5 / static_cast<double>(band.size()));
    const LatticePoints low =
        make_lattice(LatticeType::close_packed, 2, {0, 0, 0}, {1, 0.25, 0}, n_out / 2);
    const LatticePoints high =
        make_lattice(LatticeType::close_packed, 2, {0, 0.75, 0}, {1, 1, 0}, n_out / 2);
    append(g, low, 1.0 * 0.25 / static_cast<double>(low.size()));
    append(g, high, 1.0 * 0.25 / static_cast<double>(high.size()));
    rho.resize(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
      const bool inside = g.y[i] > 0.25 && g.y[i] < 0.75;
      rho[i] = inside ? 2.0 : 1.0;
      g.vx[i] = inside ? 0.5 : -0.5;
    }
  }
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.vy[i] = p.amplitude * std::sin(4.0 * std::numbers::pi * g.x[i]);
    g.u[i] = p.pressure / ((o.eos.gamma - 1.0) * rho[i]);
  }
  finish_particles(g, 2, o.eta, rho);
  return ic;
}

InitialConditions gresho_setup(const GreshoParams& p, const SphOptions& o) {
  require_adiabatic(o, "gresho");
  UniformParams up;
  up.dim = 2;
  up.n_particles = p.n_particles;
  up.rho = 1.0;
  up.lattice = p.lattice;
  up.box = Box{{-0.5, -0.5, 0}, {0.5, 0.5, 0}, {true, true, false}};
  InitialConditions ic = uniform_setup(up, o);
  GasState& g = ic.gas;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r = std::hypot(g.x[i], g.y[i]);
    double vphi, P;
    if (r < 0.2) {
      vphi = 5.0 * r;
      P = 5.0 + 12.5 * r * r;
    } else if (r < 0.4) {
      vphi = 2.0 - 5.0 * r;
      P = 9.0 + 12.5 * r * r - 20.0 * r + 4.0 * std::log(5.0 * r);
    } else {
      vphi = 0.0;
      P = 3.0 + 4.0 * std::log(2.0);
    }
    const double c = r > 0 ? g.x[i] / r : 1.0, s = r > 0 ? g.y[i] / r : 0.0;
    g.vx[i] = -vphi * s;
    g.vy[i] = vphi * c;
    g.u[i] = P / ((o.eos.gamma - 1.0) * 1.0);
  }
  return ic;
}

double kh_mode_amplitude(const GasState& g, double k, double y_lower, double y_upper) {
  // McNally, Lyra & Passy (2012, ApJS 201, 18, eqs. 10-13) with particle volumes m/rho: the
  // sin and cos projections of v_y weighted by exp(-k |y - y_interface|) (the linear
  // eigenfunction's decay), each particle taking its nearer interface; M = 2 |(S, C)| / D.
  double S = 0, C = 0, D = 0;
  const double mid = 0.5 * (y_lower + y_upper);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double V = g.m[i] / g.rho[i];
    const double yi = g.y[i] < mid ? y_lower : y_upper;
    const double w = V * std::exp(-k * std::abs(g.y[i] - yi));
    S += g.vy[i] * std::sin(k * g.x[i]) * w;
    C += g.vy[i] * std::cos(k * g.x[i]) * w;
    D += w;
  }
  if (!(D > 0)) throw InputError("kh_mode_amplitude: no particles");
  return 2.0 * std::hypot(S / D, C / D);
}

}  // namespace orbita::sph
