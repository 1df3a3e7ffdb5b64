#pragma once
// Dehnen & Aly (2012, MNRAS 425, 1068, sec. 5.1 and fig. 6) self-contribution correction for the
// Wendland kernels. Their Fourier transforms are non-negative, so on any regular (lattice or
// glass-like) arrangement the aliasing terms of the density sum all add up positively and
// rho = sum_j m_j W_ij overestimates the density by a fraction that falls like 1/N_H. They fit
//   rho_i -> rho_i - epsilon(N_H) m_i W(0, h_i),   epsilon = e0 (N_H / 100)^(-p),
// with N_H = (4 pi / 3) (R h / Delta)^3 the number of neighbours inside the support radius R h:
//   C2: e0 = 0.0294, p = 0.977;   C4: e0 = 0.01216, p = 1.579;   C6: e0 = 0.0116, p = 2.236.
// The fits are for 3D; the B-splines and the Gaussian have sign-changing transforms (errors of
// either sign that do not shrink monotonically), for which epsilon = 0.
//
// In the solver (hydro_impl.hpp) the correction is the self term of the sum weighted by 1 - eps:
//   rho_i(h) = sum_{j != i} m_j W(r_ij, h) + (1 - eps) m_i W(0, h),
//   d rho_i/dh = sum_{j != i} m_j dW(r_ij, h)/dh + (1 - eps) m_i dW(0, h)/dh,
// with dW(0, h)/dh = -d W(0, h)/h. eps is a constant of the run (it depends on eta only), so the
// self term still has no position gradient: forces stay pairwise antisymmetric and Omega is the
// exact derivative of the corrected rho (energy consistent).
#include <cmath>
#include <numbers>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kind.hpp"

namespace orbita::kernels {

// N_H for a kernel of support `radius` (in units of h) at h = eta (m/rho)^(1/3), 3D.
inline double neighbours_in_support(double radius, double eta) {
  const double Rh = radius * eta;
  return 4.0 * std::numbers::pi / 3.0 * Rh * Rh * Rh;
}

// epsilon of Dehnen & Aly (2012) for the kernel at N_H neighbours (0 for non-Wendland kernels).
inline double dehnen_aly_epsilon(KernelKind k, double n_h) {
  double e0 = 0, p = 0;
  switch (k) {
    case KernelKind::wendland_c2:
      e0 = 0.0294, p = 0.977;
      break;
    case KernelKind::wendland_c4:
      e0 = 0.01216, p = 1.579;
      break;
    case KernelKind::wendland_c6:
      e0 = 0.0116, p = 2.236;
      break;
    default:
      return 0.0;
  }
  return e0 * std::pow(n_h / 100.0, -p);
}

// [sph] self_correction: "auto" = dehnen_aly for the Wendland kernels in 3D (as SWIFT does),
// none otherwise; "dehnen_aly" requests it (an error where the fit does not exist); "none" off.
enum class SelfCorrection { automatic, dehnen_aly, none };

constexpr bool is_wendland(KernelKind k) {
  return k == KernelKind::wendland_c2 || k == KernelKind::wendland_c4 ||
         k == KernelKind::wendland_c6;
}

// The eps the solver applies for `mode`, kernel k of support `radius` (units of h), `dim`
// dimensions and h = eta (m/rho)^(1/d). InputError for "dehnen_aly" with a non-Wendland kernel
// or dim != 3, and when eps >= 1 (eta so small that the self term would not be positive).
inline double self_correction_epsilon(SelfCorrection mode, KernelKind k, int dim, double radius,
                                      double eta) {
  if (mode == SelfCorrection::none) return 0.0;
  const bool fitted = is_wendland(k) && dim == 3;
  if (mode == SelfCorrection::dehnen_aly && !fitted)
    throw InputError(
        std::string("[sph] self_correction = \"dehnen_aly\": Dehnen & Aly (2012) fitted "
                    "the correction for the Wendland kernels in 3D only, not kernel \"") +
        std::string(kernel_name(k)) + "\" in " + std::to_string(dim) +
        "D (use \"auto\" or \"none\")");
  if (!fitted) return 0.0;
  const double eps = dehnen_aly_epsilon(k, neighbours_in_support(radius, eta));
  if (!(eps < 1.0))
    throw InputError("[sph] self_correction: the Dehnen & Aly (2012) eps = " + std::to_string(eps) +
                     " at eta = " + std::to_string(eta) +
                     " is >= 1 (too few neighbours); raise eta or set self_correction = \"none\"");
  return eps;
}

}  // namespace orbita::kernels
