#pragma once
// Wendland C2, C4, C6 kernels (Wendland 1995; Dehnen & Aly 2012, MNRAS 425, 1068, table 1),
// the functions positive definite in up to three dimensions, used in 1D/2D/3D with the
// per-dimension normalisation. Support 2 h (Phantom convention), i.e. with r = q/2:
//   C2: (1-r)^4 (1 + 4r),  C4: (1-r)^6 (1 + 6r + 35/3 r^2),  C6: (1-r)^8 (1 + 8r + 25r^2 + 32r^3).
#include <numbers>
#include <string_view>

#include "orbita/kernels/kind.hpp"
#include "orbita/kernels/polynomial_kernel.hpp"

namespace orbita::kernels {

namespace detail {
template <std::size_t N, std::size_t M>
constexpr PiecewiseShape<N + M, 1> wendland_shape(const Poly<M>& factor) {
  PiecewiseShape<N + M, 1> s{};
  s.upper[0] = 2.0;
  s.coef[0] =
      multiply<N, M>(power_of_difference<N>(1.0 / static_cast<double>(1u << N), 2.0, N), factor);
  return s;
}
}  // namespace detail

struct WendlandC2Spec {
  static constexpr KernelKind kind = KernelKind::wendland_c2;
  static constexpr std::string_view name = "wendland_c2";
  static constexpr double radius = 2.0;
  static constexpr std::array<double, 3> sigma{3.0 / 4.0, 7.0 / (4.0 * std::numbers::pi),
                                               21.0 / (16.0 * std::numbers::pi)};
  static constexpr auto shape = finalise(detail::wendland_shape<4, 1>({1.0, 2.0}), sigma[2]);
};
using WendlandC2Kernel = PolynomialKernel<WendlandC2Spec>;

struct WendlandC4Spec {
  static constexpr KernelKind kind = KernelKind::wendland_c4;
  static constexpr std::string_view name = "wendland_c4";
  static constexpr double radius = 2.0;
  static constexpr std::array<double, 3> sigma{27.0 / 32.0, 9.0 / (4.0 * std::numbers::pi),
                                               495.0 / (256.0 * std::numbers::pi)};
  static constexpr auto shape =
      finalise(detail::wendland_shape<6, 2>({1.0, 3.0, 35.0 / 12.0}), sigma[2]);
};
using WendlandC4Kernel = PolynomialKernel<WendlandC4Spec>;

struct WendlandC6Spec {
  static constexpr KernelKind kind = KernelKind::wendland_c6;
  static constexpr std::string_view name = "wendland_c6";
  static constexpr double radius = 2.0;
  static constexpr std::array<double, 3> sigma{15.0 / 16.0, 39.0 / (14.0 * std::numbers::pi),
                                               1365.0 / (512.0 * std::numbers::pi)};
  static constexpr auto shape =
      finalise(detail::wendland_shape<8, 3>({1.0, 4.0, 25.0 / 4.0, 4.0}), sigma[2]);
};
using WendlandC6Kernel = PolynomialKernel<WendlandC6Spec>;

}  // namespace orbita::kernels
