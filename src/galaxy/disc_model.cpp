#include "orbita/galaxy/disc_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace orbita::galaxy {

namespace {
constexpr double kPi = std::numbers::pi;
}

double exponential_surface_density(double M, double Rd, double R) {
  return M / (2 * kPi * Rd * Rd) * std::exp(-R / Rd);
}

double exponential_disc_vc2(double M, double Rd, double R) {
  if (!(M > 0) || !(R > 0)) return 0.0;
  const double y = R / (2 * Rd);
  if (y > 300) return M / R;  // Keplerian; the Bessel products underflow/overflow beyond
  const double s0 = M / (2 * kPi * Rd * Rd);
  return 4 * kPi * s0 * Rd * y * y *
         (std::cyl_bessel_i(0.0, y) * std::cyl_bessel_k(0.0, y) -
          std::cyl_bessel_i(1.0, y) * std::cyl_bessel_k(1.0, y));
}

CircularSpeeds2 circular_speeds2(const DiscGalaxyParams& p, double R) {
  CircularSpeeds2 c;
  c.stars = exponential_disc_vc2(p.stellar_disc_mass(), p.disc_scale_length, R);
  c.gas = exponential_disc_vc2(p.gas_mass(), p.gas_scale_length, R);
  if (p.bulge_mass > 0) c.bulge = std::pow(gravity::circular_velocity(bulge_model(p), R), 2);
  c.halo = std::pow(gravity::circular_velocity(halo_model(p), R), 2);
  return c;
}

double total_vc2(const DiscGalaxyParams& p, double R) {
  return circular_speeds2(p, R).total();
}

double kappa(const DiscGalaxyParams& p, double R) {
  const double h = 1e-4 * R;
  const double dv2 = (total_vc2(p, R + h) - total_vc2(p, R - h)) / (2 * h);
  return std::sqrt(std::max(dv2 / R + 2 * total_vc2(p, R) / (R * R), 0.0));
}

namespace {

double sigma_R(const DiscGalaxyParams& p, double R) {
  return p.toomre_q * 3.36 *
         exponential_surface_density(p.stellar_disc_mass(), p.disc_scale_length, R) / kappa(p, R);
}

}  // namespace

DiscMoments stellar_moments(const DiscGalaxyParams& p, double R) {
  DiscMoments m;
  const double k = kappa(p, R), vc2 = total_vc2(p, R), omega2 = vc2 / (R * R);
  m.sigma_R = sigma_R(p, R);
  const double sigma_disc =
      exponential_surface_density(p.stellar_disc_mass(), p.disc_scale_length, R) +
      exponential_surface_density(p.gas_mass(), p.gas_scale_length, R);
  m.sigma_z = std::sqrt(kPi * sigma_disc * p.disc_scale_height);
  const double ratio = k * k / (4 * omega2);  // sigma_phi^2 / sigma_R^2
  m.sigma_phi = m.sigma_R * std::sqrt(ratio);
  // dln(Sigma sigma_R^2)/dln R by central differences in ln R.
  const double h = 1e-4;
  const auto ln_p = [&](double r) {
    const double s = sigma_R(p, r);
    return std::log(exponential_surface_density(p.stellar_disc_mass(), p.disc_scale_length, r) * s *
                    s);
  };
  const double slope = (ln_p(R * std::exp(h)) - ln_p(R * std::exp(-h))) / (2 * h);
  const double v2 = vc2 + m.sigma_R * m.sigma_R * (1 - ratio + slope);
  m.mean_vphi = std::sqrt(std::max(v2, 0.0));
  return m;
}

double gas_vphi(const DiscGalaxyParams& p, double R, double gamma) {
  return std::sqrt(std::max(total_vc2(p, R) - (gamma - 1) * p.gas_u * R / p.gas_scale_length, 0.0));
}

}  // namespace orbita::galaxy
