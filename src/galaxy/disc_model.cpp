#include "orbita/galaxy/disc_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace orbita::galaxy {

double exponential_surface_density(double M, double Rd, double R) {
  return M / (2 * std::numbers::pi * Rd * Rd) * std::exp(-R / Rd);
}

double exponential_disc_vc2(double M, double Rd, double R) {
  if (!(M > 0) || !(R > 0)) return 0.0;
  const double y = R / (2 * Rd);
  if (y > 300) return M / R;  // Keplerian; the Bessel products underflow/overflow beyond
  const double s0 = M / (2 * std::numbers::pi * Rd * Rd);
  return 4 * std::numbers::pi * s0 * Rd * y * y *
         (std::cyl_bessel_i(0.0, y) * std::cyl_bessel_k(0.0, y) -
          std::cyl_bessel_i(1.0, y) * std::cyl_bessel_k(1.0, y));
}

GalaxyModel::GalaxyModel(const DiscGalaxyParams& params)
    : p(params),
      stars(params.disc_scale_length, params.disc_scale_height),
      gas(params.gas_scale_length == params.disc_scale_length &&
                  params.gas_scale_height == params.disc_scale_height
              ? stars
              : ThickDiscCurve(params.gas_scale_length, params.gas_scale_height)) {}

CircularSpeeds2 circular_speeds2(const GalaxyModel& m, double R) {
  const DiscGalaxyParams& p = m.p;
  CircularSpeeds2 c;
  c.stars = m.stars.vc2(p.stellar_disc_mass(), R);
  c.gas = m.gas.vc2(p.gas_mass(), R);
  if (p.bulge_mass > 0) c.bulge = std::pow(gravity::circular_velocity(bulge_model(p), R), 2);
  c.halo = std::pow(gravity::circular_velocity(halo_model(p), R), 2);
  return c;
}

double total_vc2(const GalaxyModel& m, double R) {
  return circular_speeds2(m, R).total();
}

double kappa(const GalaxyModel& p, double R) {
  const double h = 1e-4 * R;
  const double dv2 = (total_vc2(p, R + h) - total_vc2(p, R - h)) / (2 * h);
  return std::sqrt(std::max(dv2 / R + 2 * total_vc2(p, R) / (R * R), 0.0));
}

namespace {

double sigma_R(const GalaxyModel& m, double R) {
  const DiscGalaxyParams& p = m.p;
  return p.toomre_q * 3.36 *
         exponential_surface_density(p.stellar_disc_mass(), p.disc_scale_length, R) / kappa(m, R);
}

}  // namespace

DiscMoments stellar_moments(const GalaxyModel& g, double R) {
  const DiscGalaxyParams& p = g.p;
  DiscMoments m;
  const double k = kappa(g, R), vc2 = total_vc2(g, R), omega2 = vc2 / (R * R);
  m.sigma_R = sigma_R(g, R);
  const double sigma_disc =
      exponential_surface_density(p.stellar_disc_mass(), p.disc_scale_length, R) +
      exponential_surface_density(p.gas_mass(), p.gas_scale_length, R);
  m.sigma_z = std::sqrt(std::numbers::pi * sigma_disc * p.disc_scale_height);
  const double ratio = k * k / (4 * omega2);  // sigma_phi^2 / sigma_R^2
  m.sigma_phi = m.sigma_R * std::sqrt(ratio);
  // dln(Sigma sigma_R^2)/dln R by central differences in ln R.
  const double h = 1e-4;
  const auto ln_p = [&](double r) {
    const double s = sigma_R(g, r);
    return std::log(exponential_surface_density(p.stellar_disc_mass(), p.disc_scale_length, r) * s *
                    s);
  };
  const double slope = (ln_p(R * std::exp(h)) - ln_p(R * std::exp(-h))) / (2 * h);
  const double v2 = vc2 + m.sigma_R * m.sigma_R * (1 - ratio + slope);
  m.mean_vphi = std::sqrt(std::max(v2, 0.0));
  return m;
}

double gas_vphi(const GalaxyModel& m, double R, double gamma) {
  return std::sqrt(
      std::max(total_vc2(m, R) - (gamma - 1) * m.p.gas_u * R / m.p.gas_scale_length, 0.0));
}

}  // namespace orbita::galaxy
