// Gas disc around a star: Sigma ∝ R^-p, locally isothermal (see setups.hpp).
#include <cmath>
#include <numbers>
#include <random>

#include "orbita/core/errors.hpp"
#include "orbita/sph/gravity_setups.hpp"

namespace orbita::sph {

InitialConditions disc_setup(const DiscParams& p, double Ms, SphOptions& o) {
  if (!(p.r_out > p.r_in && p.r_in > 0)) throw InputError("disc setup: need 0 < r_in < r_out");
  if (!(Ms > 0)) throw InputError("disc setup: the star (body 0) needs a positive mass");
  const double q = o.eos.q;
  o.eos.type = EosType::locally_isothermal;
  o.eos.r0 = p.r0;
  o.eos.cs = p.aspect_ratio * std::sqrt(Ms / p.r0);
  const auto cs_at = [&](double R) { return o.eos.cs * std::pow(R / p.r0, -q); };
  const auto H_at = [&](double R) { return cs_at(R) / std::sqrt(Ms / (R * R * R)); };
  // Sigma(R) = Sigma0 (R/r0)^-p, normalised to disc_mass.
  const double e = 2.0 - p.p;
  const double I = std::abs(e) < 1e-12 ? std::log(p.r_out / p.r_in)
                                       : (std::pow(p.r_out, e) - std::pow(p.r_in, e)) / e;
  const double sigma0 = p.disc_mass / (2.0 * std::numbers::pi * std::pow(p.r0, p.p) * I);
  const auto n = static_cast<std::size_t>(std::max(1.0, std::round(p.n_particles)));
  InitialConditions ic;
  ic.dim = 3;
  const double L = 100.0 * p.r_out;
  ic.box = Box{{-L, -L, -L}, {L, L, L}, {false, false, false}};
  GasState& g = ic.gas;
  g.resize(n);
  std::vector<double> rho(n);
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    // Radius by inverse transform of M(<R) ∝ R^(2-p) (log for p = 2); stratified in i for a
    // smooth radial profile, random azimuth and height.
    const double f = (i + uni(rng)) / static_cast<double>(n);
    const double R =
        std::abs(e) < 1e-12
            ? p.r_in * std::pow(p.r_out / p.r_in, f)
            : std::pow(std::pow(p.r_in, e) + f * (std::pow(p.r_out, e) - std::pow(p.r_in, e)),
                       1.0 / e);
    const double ph = 2.0 * std::numbers::pi * uni(rng), H = H_at(R), z = H * gauss(rng);
    const double c = cs_at(R);
    const double vphi = std::sqrt(std::max(Ms / R - c * c * (p.p + q + 1.5), 0.0));
    g.x[i] = R * std::cos(ph);
    g.y[i] = R * std::sin(ph);
    g.z[i] = z;
    g.vx[i] = -vphi * std::sin(ph);
    g.vy[i] = vphi * std::cos(ph);
    g.m[i] = p.disc_mass / static_cast<double>(n);
    g.u[i] = 1.5 * c * c;
    const double sigma = sigma0 * std::pow(R / p.r0, -p.p);
    rho[i] = sigma / (std::sqrt(2.0 * std::numbers::pi) * H) * std::exp(-0.5 * z * z / (H * H));
  }
  finish_particles(g, 3, o.eta, rho);
  // alpha_AV from alpha_SS ≈ alpha_AV <h> / (10 H), <h> the mean h of the particles within
  // 10 % of r0 and |z| < H (midplane), H at r0.
  double hs = 0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double R = std::hypot(g.x[i], g.y[i]);
    if (std::abs(R - p.r0) < 0.1 * p.r0 && std::abs(g.z[i]) < H_at(R)) hs += g.h[i], ++k;
  }
  if (k == 0) throw InputError("disc setup: no particles near r0 to calibrate alpha_ss");
  const double hmean = hs / k;
  o.alpha = 10.0 * p.alpha_ss * H_at(p.r0) / hmean;
  o.alpha_max = std::max(o.alpha_max, o.alpha);
  o.av_switch = ViscositySwitch::none;
  return ic;
}

}  // namespace orbita::sph
