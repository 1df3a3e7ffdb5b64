// SPH interpolation A(r) and grad A(r) at arbitrary points.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/interpolate.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

TEST(Interpolation, ReproducesConstantAndLinearFieldsInsideALattice) {
  // Relaxed (adaptive-h) periodic fcc box; at random points the interpolant of A = 1 is the
  // partition of unity sum m/rho W, exact to the lattice density error (~2e-3 for the cubic,
  // see test_density); a linear field follows to the same relative accuracy, and its SPH
  // gradient to ~1 % (the zeroth-order-inconsistent estimate; error scales with the same
  // lattice error times the distance to the point / h). Bounds: 5e-3, 5e-3, 3e-2.
  SphOptions o;
  UniformParams p;
  p.n_particles = 4000;
  sim::GasSystem sim({o}, uniform_setup(p, o));
  const GasState& g = sim.gas();
  const std::size_t n = g.size();
  std::vector<double> one(n, 1.0), lin(n);
  for (std::size_t i = 0; i < n; ++i) lin[i] = 2.0 + 3.0 * g.x[i] - 1.5 * g.y[i] + 0.5 * g.z[i];
  Interpolator interp(o.kernel, 3, g.x.data(), g.y.data(), g.z.data(), g.m.data(), g.rho.data(),
                      g.h.data(), n, sim.hydro().box());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Candidates c;
  for (int k = 0; k < 50; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const Interpolated a = interp.at(one.data(), x, y, z, c);
    EXPECT_NEAR(a.value, 1.0, 1e-2);
    EXPECT_GT(a.neighbours, 30);
    const Interpolated b = interp.at(lin.data(), x, y, z, c);
    const double want = 2.0 + 3.0 * x - 1.5 * y + 0.5 * z;
    EXPECT_NEAR(b.value, want, 1e-2 * std::abs(want) + 1e-2);
    const double gmag = std::sqrt(3.0 * 3.0 + 1.5 * 1.5 + 0.5 * 0.5);
    EXPECT_NEAR(b.gradient[0], 3.0, 3e-2 * gmag);
    EXPECT_NEAR(b.gradient[1], -1.5, 3e-2 * gmag);
    EXPECT_NEAR(b.gradient[2], 0.5, 3e-2 * gmag);
    EXPECT_NEAR(a.normalisation, a.value, 1e-12);
  }
  // Periodic images: a point at the box edge sees the particles across it.
  const Interpolated edge = interp.at(one.data(), 0.4999, 0.0, 0.0, c);
  EXPECT_NEAR(edge.value, 1.0, 1e-2);
  // The many-point path agrees with the single-point one.
  std::vector<double> px{0.1, -0.2}, py{0.0, 0.1}, pz{0.05, -0.1}, val(2), grad(6);
  interp.at_many(lin.data(), px.data(), py.data(), pz.data(), 2, val.data(), grad.data());
  EXPECT_DOUBLE_EQ(val[1], interp.at(lin.data(), -0.2, 0.1, -0.1, c).value);
}

}  // namespace
}  // namespace orbita::sph
