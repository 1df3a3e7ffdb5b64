#pragma once
// SPH interpolation at arbitrary points (the lecture's A(r) = sum_j m_j A_j/rho_j W(|r - r_j|,
// h_j)) and its gradient, for analysis and rendering. Each particle contributes with its own h_j
// (scatter form, as SPLASH does). The gradient is the difference form
// grad A = sum_j V_j (A_j - A_bar) grad W, V_j = m_j/rho_j, A_bar = A(r)/S(r), which is exact for
// a constant field; the plain sum_j V_j A_j grad W carries an error A grad S of order 10 %.
// S(r) = sum_j V_j W (the partition of unity, ~1) is returned for Shepard normalisation.
#include <array>
#include <vector>

#include "orbita/kernels/kind.hpp"
#include "orbita/sph/box.hpp"
#include "orbita/sph/tree.hpp"

namespace orbita::sph {

struct Interpolated {
  double value = 0;          // A(r)
  double normalisation = 0;  // S(r) = sum_j m_j/rho_j W
  std::array<double, 3> gradient{0, 0, 0};
  int neighbours = 0;
};

class Interpolator {
 public:
  // The arrays must outlive the interpolator unchanged (they are not copied).
  Interpolator(kernels::KernelKind kernel, int dim, const double* x, const double* y,
               const double* z, const double* m, const double* rho, const double* h, std::size_t n,
               const Box& box = Box{{0, 0, 0}, {0, 0, 0}, {false, false, false}});

  // A and grad A at (px, py, pz) for per-particle values A[j]; `scratch` is reused storage.
  Interpolated at(const double* A, double px, double py, double pz, Candidates& scratch) const;
  // Many points in parallel: value[k] (and gradient[3k..3k+2] if not null).
  void at_many(const double* A, const double* px, const double* py, const double* pz,
               std::size_t npoints, double* value, double* gradient) const;

  double kernel_radius() const { return radius_; }

 private:
  kernels::KernelKind kernel_;
  int dim_;
  const double *m_, *rho_, *h_;
  double radius_;
  NeighbourTree tree_;
};

}  // namespace orbita::sph
