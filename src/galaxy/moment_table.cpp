#include "moment_table.hpp"

#include <cmath>

namespace orbita::galaxy {

namespace {
constexpr int kN = 1000;
}

MomentTable::MomentTable(const GalaxyModel& g, double scale_length, double gamma)
    : g_(g), gamma_(gamma), m_(kN), gas_(kN) {
  l0_ = std::log(1e-3 * scale_length);
  dl_ = (std::log(60 * scale_length) - l0_) / (kN - 1);
  for (int i = 0; i < kN; ++i) {
    const double R = std::exp(l0_ + i * dl_);
    m_[i] = stellar_moments(g, R);
    gas_[i] = gas_vphi(g, R, gamma);
  }
}

std::pair<int, double> MomentTable::locate(double R) const {
  const double x = (std::log(R) - l0_) / dl_;
  if (!(x >= 0 && x < kN - 1)) return {-1, 0.0};
  const int i = static_cast<int>(x);
  return {i, x - i};
}

DiscMoments MomentTable::moments(double R) const {
  const auto [i, t] = locate(R);
  if (i < 0) return stellar_moments(g_, R);
  const DiscMoments &a = m_[i], &b = m_[i + 1];
  const auto mix = [t = t](double u, double v) { return u + t * (v - u); };
  return {mix(a.sigma_R, b.sigma_R), mix(a.sigma_z, b.sigma_z), mix(a.sigma_phi, b.sigma_phi),
          mix(a.mean_vphi, b.mean_vphi)};
}

double MomentTable::gas(double R) const {
  const auto [i, t] = locate(R);
  return i < 0 ? gas_vphi(g_, R, gamma_) : gas_[i] + t * (gas_[i + 1] - gas_[i]);
}

}  // namespace orbita::galaxy
