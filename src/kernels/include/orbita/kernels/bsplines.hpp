#pragma once
// Schoenberg B-spline kernels M4 (cubic), M5 (quartic), M6 (quintic) (Monaghan 1992, 2005;
// Price 2012, J. Comp. Phys. 231, 759, eqs. 6-8). Shapes written as sums of truncated powers
// a (b - q)_+^n, expanded per interval at compile time.
#include <numbers>
#include <string_view>

#include "orbita/kernels/kind.hpp"
#include "orbita/kernels/polynomial_kernel.hpp"

namespace orbita::kernels {

namespace detail {
// Sum of a_i (b_i - q)^n over the terms with b_i > q, on each interval between consecutive b_i.
template <std::size_t N, std::size_t Terms>
constexpr PiecewiseShape<N, Terms> truncated_power_shape(const std::array<double, Terms>& a,
                                                         const std::array<double, Terms>& b) {
  // b sorted ascending; piece p = [b_{p-1}, b_p) gets the terms i >= p.
  PiecewiseShape<N, Terms> s{};
  for (std::size_t p = 0; p < Terms; ++p) {
    s.upper[p] = b[p];
    for (std::size_t i = p; i < Terms; ++i)
      s.coef[p] = add(s.coef[p], power_of_difference<N>(a[i], b[i], N));
  }
  return s;
}
}  // namespace detail

// The lecture's compact cubic spline: W = 1/(pi h^3) [1 - 1.5 q^2 + 0.75 q^3] for q < 1,
// 1/(4 pi h^3) (2 - q)^3 for 1 <= q < 2 (3D). f = (2-q)^3/4 - (1-q)^3.
struct CubicSpec {
  static constexpr KernelKind kind = KernelKind::cubic;
  static constexpr std::string_view name = "cubic";
  static constexpr double radius = 2.0;
  static constexpr std::array<double, 3> sigma{2.0 / 3.0, 10.0 / (7.0 * std::numbers::pi),
                                               1.0 / std::numbers::pi};
  static constexpr auto shape =
      finalise(detail::truncated_power_shape<3, 2>({-1.0, 0.25}, {1.0, 2.0}), sigma[2]);
};
using CubicKernel = PolynomialKernel<CubicSpec>;

// M5 quartic: f = (5/2-q)^4 - 5 (3/2-q)^4 + 10 (1/2-q)^4, support 2.5 h.
struct QuarticSpec {
  static constexpr KernelKind kind = KernelKind::quartic;
  static constexpr std::string_view name = "quartic";
  static constexpr double radius = 2.5;
  static constexpr std::array<double, 3> sigma{1.0 / 24.0, 96.0 / (1199.0 * std::numbers::pi),
                                               1.0 / (20.0 * std::numbers::pi)};
  static constexpr auto shape =
      finalise(detail::truncated_power_shape<4, 3>({10.0, -5.0, 1.0}, {0.5, 1.5, 2.5}), sigma[2]);
};
using QuarticKernel = PolynomialKernel<QuarticSpec>;

// M6 quintic: f = (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, support 3 h.
struct QuinticSpec {
  static constexpr KernelKind kind = KernelKind::quintic;
  static constexpr std::string_view name = "quintic";
  static constexpr double radius = 3.0;
  static constexpr std::array<double, 3> sigma{1.0 / 120.0, 7.0 / (478.0 * std::numbers::pi),
                                               1.0 / (120.0 * std::numbers::pi)};
  static constexpr auto shape =
      finalise(detail::truncated_power_shape<5, 3>({15.0, -6.0, 1.0}, {1.0, 2.0, 3.0}), sigma[2]);
};
using QuinticKernel = PolynomialKernel<QuinticSpec>;

}  // namespace orbita::kernels
