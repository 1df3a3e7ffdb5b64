#include "gauss_radau.hpp"

namespace orbita::nbody::detail {

GaussRadau::GaussRadau() {
  // Basis polynomial of g_(k+1): h (h - h_1) ... (h - h_k); expand in powers of h.
  for (int k = 0; k < kStages; ++k) {
    std::array<double, kStages + 1> p{};  // p[m] = coefficient of h^m
    p[1] = 1.0;                           // h
    for (int i = 1; i <= k; ++i) {
      std::array<double, kStages + 1> q{};
      for (int m = 0; m < kStages; ++m) {
        q[m + 1] += p[m];
        q[m] -= h[i] * p[m];
      }
      p = q;
    }
    for (int j = 0; j < kStages; ++j) c[k][j] = p[j + 1];
  }
}

const GaussRadau& gauss_radau() {
  static const GaussRadau g;  // immutable after construction
  return g;
}

}  // namespace orbita::nbody::detail
