// Summation density of an infinite perfect lattice: the discreteness error of the SPH density
// estimate, independent of any box, tree or solver.
//
// By the Poisson summation formula, for points of number density n on a Bravais lattice,
//   sum_j W(|r_j|, h) = n sum_G W~(|G| h),
// the sum running over the reciprocal lattice vectors G; the G = 0 term is the continuum value
// n, so the relative error is sum_{G != 0} W~(|G| h). For the B-splines W~ is a power of a sinc
// and changes sign, so the error oscillates with eta and has zeros (e.g. M4 in 1D at h/dx = 1, 2);
// for the Wendland functions W~ >= 0 and the error is positive and decays monotonically, the
// bias of Dehnen & Aly (2012, sec. 5). (fcc is a Bravais lattice with the primitive vectors
// used below; its 4-point cubic cell is only the conventional cell.)
#include <cmath>
#include <vector>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/kernels/self_correction.hpp"
#include "orbita/sph/lattice.hpp"

namespace orbita::sph {

namespace {

// Squared distances from the origin of every lattice point within `rmax`, lattice of unit number
// density: line (1D), square or triangular (2D), simple cubic or face-centred cubic (3D).
std::vector<double> lattice_r2(LatticeType type, int dim, double rmax) {
  std::array<std::array<double, 3>, 3> a{};  // primitive vectors, one point per cell
  if (dim == 1 || type == LatticeType::cubic) {
    for (int k = 0; k < dim; ++k) a[k][k] = 1.0;
  } else if (dim == 2) {
    const double s = std::sqrt(2.0 / std::sqrt(3.0));  // cell area sqrt(3)/2 s^2 = 1
    a[0] = {s, 0, 0};
    a[1] = {0.5 * s, 0.5 * std::sqrt(3.0) * s, 0};
  } else {
    const double b = std::cbrt(4.0) / 2.0;  // half the cubic cell side cbrt(4) (4 points per cell)
    a[0] = {0, b, b};
    a[1] = {b, 0, b};
    a[2] = {b, b, 0};
  }
  // Every primitive vector and the cell skew keep |index| <= 2 rmax for |x| < rmax.
  const int n = static_cast<int>(std::ceil(2.0 * rmax)) + 2;
  const int n1 = n, n2 = dim > 1 ? n : 0, n3 = dim > 2 ? n : 0;
  std::vector<double> r2;
  for (int i = -n1; i <= n1; ++i)
    for (int j = -n2; j <= n2; ++j)
      for (int k = -n3; k <= n3; ++k) {
        double d2 = 0;
        for (int c = 0; c < 3; ++c) {
          const double x = i * a[0][c] + j * a[1][c] + k * a[2][c];
          d2 += x * x;
        }
        if (d2 < rmax * rmax) r2.push_back(d2);
      }
  return r2;
}

template <class K, int D>
double self_consistent_error(const std::vector<double>& r2, double eta, double epsilon) {
  // Unit masses at unit number density: rho0 = 1. Fixed-point iteration of
  // rho = sum_j W(r_j, h) - epsilon W(0, h), h = eta rho^(-1/d); it converges because the lattice
  // sum depends on h only through the small aliasing term.
  double rho = 1.0;
  for (int it = 0; it < 100; ++it) {
    const double h = eta * std::pow(rho, -1.0 / D);
    double s = 0;
    for (double d2 : r2) s += kernels::Kernel<K, D>::W(std::sqrt(d2), h);
    s -= epsilon * kernels::Kernel<K, D>::W(0.0, h);
    const bool done = std::abs(s - rho) < 1e-15;
    rho = s;
    if (done) break;
  }
  return rho - 1.0;
}

}  // namespace

double lattice_density_error(kernels::KernelKind kernel, LatticeType type, int dim, double eta,
                             bool dehnen_aly_correction) {
  if (dim < 1 || dim > 3) throw InputError("lattice_density_error: dim must be 1, 2 or 3");
  if (!(eta > 0)) throw InputError("lattice_density_error: eta must be positive");
  if (type == LatticeType::glass)
    throw InputError("lattice_density_error: a glass is not a lattice");
  return kernels::with_kernel(kernel, [&](auto k) {
    using K = decltype(k);
    if (dehnen_aly_correction && dim != 3)
      throw InputError("lattice_density_error: the Dehnen & Aly correction is fitted in 3D only");
    const double eps =
        dehnen_aly_correction
            ? kernels::dehnen_aly_epsilon(kernel, kernels::neighbours_in_support(K::radius, eta))
            : 0.0;
    // Support radius with margin for h moving by the (percent-level) density error.
    const std::vector<double> r2 = lattice_r2(type, dim, 1.1 * K::radius * eta);
    if (dim == 1) return self_consistent_error<K, 1>(r2, eta, eps);
    if (dim == 2) return self_consistent_error<K, 2>(r2, eta, eps);
    return self_consistent_error<K, 3>(r2, eta, eps);
  });
}

}  // namespace orbita::sph
