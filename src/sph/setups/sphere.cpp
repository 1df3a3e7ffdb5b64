// Spheres with a radial density profile by radial stretching of a uniform arrangement
// (Evrard 1988; Herant 1994; Price et al. 2018 sec. 4.7 "stretch mapping").
//
// A uniform distribution keeps its angular structure and is mapped radially so that the enclosed
// mass follows the target: the k-th point by distance from the centre (k = 0..n-1) gets
//   M(<r_k) / M(<R) = (k + 1/2) / n,
// i.e. each point sits at the mass midpoint of its rank, so the binned mass profile is exact to
// 1/n whatever the lattice's radial shell structure. For rho ~ r^-a (a < 3) M ~ r^(3-a) and
// r_k = R ((k + 1/2)/n)^(1/(3-a)): for Evrard's rho = M / (2 pi R^2 r), a = 1, r = R q^(1/2),
// which equals his r -> R (r_u/R)^(3/2) for the uniform radius r_u = R q^(1/3).
// The uniform arrangement is a periodic glass by default: isotropic, so the sphere's surface and
// inner shells carry no lattice planes (a cut fcc lattice gives a faceted edge, which collapses
// into a rounded cube in the column maps).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "orbita/core/errors.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {

namespace {
// Inverse of an increasing mass fraction F: [0, R] -> [0, 1] by bisection (to 1e-12 R).
double invert(const std::function<double(double)>& F, double q, double R) {
  double lo = 0, hi = R;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * R; ++it) {
    const double mid = 0.5 * (lo + hi);
    (F(mid) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

LatticePoints stretched_sphere(const SphereParams& p,
                               const std::function<double(double)>& mass_fraction) {
  if (!(p.radius > 0)) throw InputError("sphere: radius must be positive");
  if (!(p.n >= 1)) throw InputError("sphere: needs at least one particle");
  const auto n = static_cast<std::size_t>(std::round(p.n));
  // Uniform points in the cube [-1, 1]^3 with 15 % more than the ball's share (pi/6) so that the
  // n points nearest the centre form a ball; those are kept, in order of distance.
  const double n_cube = 1.15 * static_cast<double>(n) * 6.0 / std::numbers::pi + 64;
  LatticePoints cube;
  if (p.lattice == LatticeType::glass) {
    cube = make_glass(3, {-1, -1, -1}, {1, 1, 1}, static_cast<std::size_t>(n_cube), p.glass);
  } else {
    cube = make_lattice(p.lattice, 3, {-1, -1, -1}, {1, 1, 1}, n_cube);
  }
  std::vector<double> r(cube.size());
  for (std::size_t i = 0; i < cube.size(); ++i)
    r[i] = std::sqrt(cube.x[i] * cube.x[i] + cube.y[i] * cube.y[i] + cube.z[i] * cube.z[i]);
  std::vector<std::size_t> order(cube.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (order.size() < n) throw RunError("sphere: the uniform arrangement holds too few points");
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return r[a] < r[b]; });
  LatticePoints out;
  out.x.resize(n);
  out.y.resize(n);
  out.z.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    const double target = invert(mass_fraction, (k + 0.5) / static_cast<double>(n), p.radius);
    // Direction of the uniform point (the centre point, if any, goes along x).
    const double s = r[i] > 0 ? target / r[i] : 0.0;
    out.x[k] = r[i] > 0 ? cube.x[i] * s : target;
    out.y[k] = cube.y[i] * s;
    out.z[k] = cube.z[i] * s;
  }
  return out;
}

LatticePoints power_law_sphere(const SphereParams& p, double slope) {
  if (!(slope < 3)) throw InputError("sphere: density slope must be below 3 (finite mass)");
  const double R = p.radius, e = 3.0 - slope;
  return stretched_sphere(p, [R, e](double r) { return std::pow(r / R, e); });
}

}  // namespace orbita::sph
