// Eddington's inversion on a log-spaced radial table (Binney & Tremaine 2008, eq. 4.46b).
#include "orbita/galaxy/eddington.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "orbita/core/errors.hpp"

namespace orbita::galaxy {

namespace {

// d2rho/dPsi2 and drho/dPsi at r (header: the chain rule along r; rho' and rho'' of the tracer
// given, or central differences in ln r with step 1e-3, truncation error ~1e-7 relative).
struct RhoDerivatives {
  double d1, d2;
};
RhoDerivatives rho_psi_derivatives(const SphericalSystem& s, double r) {
  double rho1, rho2;
  if (s.tracer_drho && s.tracer_d2rho) {
    rho1 = s.tracer_drho(r), rho2 = s.tracer_d2rho(r);
  } else {
    constexpr double h = 1e-3;
    const double rp = s.tracer_density(r * std::exp(h)), r0 = s.tracer_density(r),
                 rm = s.tracer_density(r * std::exp(-h));
    const double dl = (rp - rm) / (2 * h), dll = (rp - 2 * r0 + rm) / (h * h);
    rho1 = dl / r, rho2 = (dll - dl) / (r * r);
  }
  const double M = s.total_mass(r);
  const double psi1 = -M / (r * r),
               psi2 = -4 * std::numbers::pi * s.total_density(r) + 2 * M / (r * r * r);
  return {rho1 / psi1, (rho2 * psi1 - rho1 * psi2) / (psi1 * psi1 * psi1)};
}

// int_{pa}^{pb} (ga + s (Psi - pa)) / sqrt(eps - Psi) dPsi, exact for g linear on the segment
// (pa < pb <= eps): with w = eps - Psi the integrand is (ga + s (eps - pa - w)) w^(-1/2).
double segment_integral(double eps, double pa, double pb, double ga, double gb) {
  const double s = (gb - ga) / (pb - pa);
  const double wa = eps - pa, wb = std::max(eps - pb, 0.0);
  const double sa = std::sqrt(wa), sb = std::sqrt(wb);
  return (ga + s * (eps - pa)) * 2 * (sa - sb) - s * (2.0 / 3.0) * (wa * sa - wb * sb);
}

}  // namespace

EddingtonDf::EddingtonDf(const SphericalSystem& s, const EddingtonGrid& g) {
  if (!(g.r_min > 0 && g.r_max > g.r_min && g.n_radii >= 16 && g.n_energies >= 16 &&
        g.n_energies <= g.n_radii))
    throw InputError("Eddington inversion: need 0 < r_min < r_max and 16 <= n_energies <= n_radii");
  const int n = g.n_radii;
  const double l0 = std::log(g.r_min), dl = (std::log(g.r_max) - l0) / (n - 1);
  lnr_.resize(n);
  psi_.resize(n);
  std::vector<double> d2(n);
  for (int k = 0; k < n; ++k) lnr_[k] = l0 + k * dl;
  if (s.potential) {
    for (int k = 0; k < n; ++k) psi_[k] = -s.potential(std::exp(lnr_[k]));
  } else {
    // Psi(r) = M(r_max)/r_max + int_r^r_max M/r'^2 dr' = ... + int M/r' dln r' (Simpson).
    const auto integrand = [&](double l) { return s.total_mass(std::exp(l)) / std::exp(l); };
    psi_[n - 1] = s.total_mass(g.r_max) / g.r_max;
    for (int k = n - 2; k >= 0; --k)
      psi_[k] =
          psi_[k + 1] +
          dl / 6 * (integrand(lnr_[k]) + 4 * integrand(lnr_[k] + dl / 2) + integrand(lnr_[k + 1]));
  }
  for (int k = 0; k < n; ++k) d2[k] = rho_psi_derivatives(s, std::exp(lnr_[k])).d2;
  const double d1_edge = rho_psi_derivatives(s, g.r_max).d1;
  if (!(psi_[0] > psi_[n - 1] && psi_[n - 1] > 0))
    throw InputError("Eddington inversion: the potential must be negative and deepen inwards");

  // f at the energies eps_j = Psi(r_k) of n_energies radii evenly spaced in ln r (from r_max
  // inwards, eps increasing): dense where f is steep, near Psi(0) (f ~ (Psi0 - eps)^(-5/2) for
  // Hernquist) as well as near 0.
  const int ne = g.n_energies;
  eps_.resize(ne);
  f_.resize(ne);
  lnf_.resize(ne);
  lneps_.resize(ne);
  const double norm = 1.0 / (std::sqrt(8.0) * std::numbers::pi * std::numbers::pi);
  for (int j = 0; j < ne; ++j) {
    const int kj = static_cast<int>(std::lround((n - 1) * (1.0 - j / (ne - 1.0))));
    const double eps = psi_[kj];
    double I = d1_edge / std::sqrt(eps);
    for (int k = n - 1; k > 0 && psi_[k] < eps; --k) {
      const double pa = psi_[k], ga = d2[k];
      double pb = psi_[k - 1], gb = d2[k - 1];
      if (pb > eps) {
        gb = ga + (gb - ga) * (eps - pa) / (pb - pa);
        pb = eps;
      }
      I += segment_integral(eps, pa, pb, ga, gb);
    }
    eps_[j] = eps;
    f_[j] = norm * I;
    if (!(f_[j] >= 0)) {
      ++negatives_;
      f_[j] = 0;
    }
    lnf_[j] = std::log(std::max(f_[j], 1e-300));
    lneps_[j] = std::log(eps);
  }
}

double EddingtonDf::f(double eps) const {
  if (!(eps > 0)) return 0.0;
  const int ne = static_cast<int>(eps_.size());
  // Linear in (ln eps, ln f); a power law beyond either end of the table.
  const double x = std::log(eps);
  const auto it = std::upper_bound(lneps_.begin(), lneps_.end(), x);
  const int j = std::clamp(static_cast<int>(it - lneps_.begin()) - 1, 0, ne - 2);
  const double t = (x - lneps_[j]) / (lneps_[j + 1] - lneps_[j]);
  return std::exp(lnf_[j] + t * (lnf_[j + 1] - lnf_[j]));
}

double EddingtonDf::psi(double r) const {
  const int n = static_cast<int>(lnr_.size());
  if (!(r > 0)) return psi_[0];
  const double dl = lnr_[1] - lnr_[0], x = (std::log(r) - lnr_[0]) / dl;
  if (x <= 0) return psi_[0];
  if (x >= n - 1) return psi_[n - 1] * std::exp(lnr_[n - 1]) / r;  // Keplerian beyond the table
  const int k = static_cast<int>(x);
  const double t = x - k;
  return psi_[k] + t * (psi_[k + 1] - psi_[k]);
}

}  // namespace orbita::galaxy
