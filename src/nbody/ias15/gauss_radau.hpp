#pragma once
// Gauss-Radau quadrature data for IAS15 (Everhart 1985; Rein & Spiegel 2015, MNRAS 446, 1424).
// The acceleration over a step is the polynomial
//   a(h) = a0 + g1 h + g2 h (h - h1) + ... + g7 h (h - h1) ... (h - h6)          (Newton form)
//        = a0 + b0 h + b1 h^2 + ... + b6 h^7                                      (power form)
// on the substeps h_k (k = 1..7) of the 8-point Gauss-Radau rule on [0, 1] (h_0 = 0).
#include <array>

namespace orbita::nbody::detail {

struct GaussRadau {
  static constexpr int kStages = 7;
  // Gauss-Radau spacings: h_0 = 0 and the roots of P_7(2h-1) + P_8(2h-1) (Legendre polynomials).
  static constexpr std::array<double, 8> h = {0.0,
                                              0.0562625605369221464656521910318,
                                              0.180240691736892364987579942780,
                                              0.352624717113169637373907769648,
                                              0.547153626330555383001448554766,
                                              0.734210177215410531523210605558,
                                              0.885320946839095768090359771030,
                                              0.977520613561287501891174488626};
  // c[k][j]: coefficient of h^(j+1) in the Newton basis polynomial of g_(k+1), so that
  // b_j = sum_{k >= j} c[k][j] g_(k+1). Computed from the spacings, not tabulated.
  std::array<std::array<double, kStages>, kStages> c{};
  GaussRadau();
};

const GaussRadau& gauss_radau();

}  // namespace orbita::nbody::detail
