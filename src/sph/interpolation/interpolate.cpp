#include "orbita/sph/interpolate.hpp"

#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"

namespace orbita::sph {

namespace {
template <class K, int Dim>
Interpolated sum_at(const double* A, const double* m, const double* rho, const double* h, double px,
                    double py, double pz, const Candidates& c) {
  using W = kernels::Kernel<K, Dim>;
  Interpolated out;
  double g0[3] = {0, 0, 0};
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::uint32_t j = c.j[k];
    const double dx = px - c.x[k], dy = py - c.y[k], dz = pz - c.z[k];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r >= K::radius * h[j]) continue;
    const double vol = m[j] / rho[j];
    const double Wr = W::W(r, h[j]);
    out.value += vol * A[j] * Wr;
    out.normalisation += vol * Wr;
    const double F = vol * W::grad_factor(r, h[j]);
    // grad_r W(|r - r_j|) = F (r - r_j): the sign of (px - x_j) is already that of r - r_j.
    out.gradient[0] += A[j] * F * dx;
    out.gradient[1] += A[j] * F * dy;
    out.gradient[2] += A[j] * F * dz;
    g0[0] += F * dx;
    g0[1] += F * dy;
    g0[2] += F * dz;
    ++out.neighbours;
  }
  // Difference form: grad A = sum_j V_j (A_j - A_bar) grad W with A_bar = A(r)/S(r), exact for
  // constant fields (Price 2012, eq. 79's first-order-consistent variant at a point).
  if (out.normalisation > 0) {
    const double abar = out.value / out.normalisation;
    for (int a = 0; a < 3; ++a) out.gradient[a] -= abar * g0[a];
  }
  return out;
}
}  // namespace

Interpolator::Interpolator(kernels::KernelKind kernel, int dim, const double* x, const double* y,
                           const double* z, const double* m, const double* rho, const double* h,
                           std::size_t n, const Box& box)
    : kernel_(kernel), dim_(dim), m_(m), rho_(rho), h_(h) {
  if (dim < 1 || dim > 3) throw InputError("interpolation dimension must be 1, 2 or 3");
  radius_ = kernels::with_kernel(kernel, [](auto k) { return decltype(k)::radius; });
  tree_.build(x, y, z, n, box);
  tree_.update_hmax(h);
}

Interpolated Interpolator::at(const double* A, double px, double py, double pz,
                              Candidates& scratch) const {
  tree_.gather_point(px, py, pz, 0.0, radius_, scratch);
  return kernels::with_kernel(kernel_, [&](auto k) {
    using K = decltype(k);
    switch (dim_) {
      case 1:
        return sum_at<K, 1>(A, m_, rho_, h_, px, py, pz, scratch);
      case 2:
        return sum_at<K, 2>(A, m_, rho_, h_, px, py, pz, scratch);
      default:
        return sum_at<K, 3>(A, m_, rho_, h_, px, py, pz, scratch);
    }
  });
}

void Interpolator::at_many(const double* A, const double* px, const double* py, const double* pz,
                           std::size_t npoints, double* value, double* gradient) const {
#pragma omp parallel
  {
    Candidates c;
#pragma omp for schedule(dynamic, 64)
    for (std::size_t k = 0; k < npoints; ++k) {
      const Interpolated r = at(A, px[k], py[k], pz[k], c);
      value[k] = r.value;
      if (gradient)
        for (int a = 0; a < 3; ++a) gradient[3 * k + a] = r.gradient[a];
    }
  }
}

}  // namespace orbita::sph
