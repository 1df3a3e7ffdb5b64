// Gas <-> point-mass softened direct summation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbita/gravity/gravity.hpp"
#include "orbita/test_support/gravity_samples.hpp"

namespace orbita::gravity {
namespace {

struct Scene {
  test::Gas gas = test::plummer(2000, 1.0, 1.0, 21);
  std::vector<Vec3> pos{Vec3(0.1, 0.0, 0.0), Vec3(-2.0, 1.0, 0.5), Vec3(0.0, 0.0, 0.0)};
  std::vector<double> m{0.5, 1e-3, 0.2}, eps{0.0, 0.05, 0.3};
};

TEST(PointMassGas, PairForcesConserveMomentumAndEnergyIsConsistent) {
  Scene s;
  const std::size_t n = s.gas.size();
  std::vector<double> ax(n, 0.0), ay(n, 0.0), az(n, 0.0), phi(n, 0.0), pphi(3, 0.0);
  std::vector<Vec3> pacc(3, Vec3::Zero());
  TreeOptions o;
  o.G = 1.5;
  const double E = point_mass_gas_forces(s.gas.view(), PointView::of(s.pos, s.m, &s.eps), o,
                                         {ax.data(), ay.data(), az.data(), phi.data()},
                                         {pacc.data(), pphi.data()});
  Vec3 p = Vec3::Zero();
  double norm = 0, e_gas = 0, e_pts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    p += s.gas.m[i] * Vec3(ax[i], ay[i], az[i]);
    norm += s.gas.m[i] * std::sqrt(ax[i] * ax[i] + ay[i] * ay[i] + az[i] * az[i]);
    e_gas += s.gas.m[i] * phi[i];
  }
  for (std::size_t k = 0; k < 3; ++k) p += s.m[k] * pacc[k], e_pts += s.m[k] * pphi[k];
  // Each pair is applied to both sides with opposite signs: rounding only (2000 x 3 terms).
  EXPECT_LT(p.norm() / norm, 1e-13);
  // The interaction energy is counted once: sum_i m_i phi_i = sum_k m_k phi_k = E.
  EXPECT_NEAR(e_gas, E, 1e-12 * std::abs(E));
  EXPECT_NEAR(e_pts, E, 1e-12 * std::abs(E));
  EXPECT_LT(E, 0.0);
}

TEST(PointMassGas, PointSeesGasParticleAsKernelDistribution) {
  // An unsoftened point at distance r from one gas particle (h): the pair uses softening h, so
  // the point's acceleration is -G m_gas dphi/dr(r, h) of the kernel (the same softened form as
  // gas-gas with equal h, from direct_accelerations), and exactly Newtonian beyond 2h.
  const double h = 0.2;
  const std::vector<double> gx{0.0}, gy{0.0}, gz{0.0}, gm{0.7}, gh{h};
  for (const double r : {0.05, 0.19, 0.3, 0.39, 0.5}) {
    std::vector<Vec3> pos{Vec3(r, 0, 0)};
    std::vector<double> pm{1e-6};
    std::vector<double> ax{0.0}, ay{0.0}, az{0.0};
    std::vector<Vec3> acc{Vec3::Zero()};
    point_mass_gas_forces(GasView::of(gx, gy, gz, gm, gh), PointView::of(pos, pm), TreeOptions{},
                          {ax.data(), ay.data(), az.data()}, {acc.data()});
    // Reference: a massless gas target with the same h at the point's place.
    const std::vector<double> tx{r}, ty{0.0}, tz{0.0}, tm{0.0}, th{h};
    std::vector<double> rx, ry, rz;
    direct_accelerations(GasView::of(gx, gy, gz, gm, gh), GasView::of(tx, ty, tz, tm, th),
                         TreeOptions{}, GasOutput::of(1, rx, ry, rz));
    // Point forces use the exact kernel shapes, gas-gas close pairs the table (< 5e-12 in
    // units of G m / h^2, see KernelTable test).
    EXPECT_NEAR(acc[0].x(), rx[0], 1e-11 * 0.7 / (h * h)) << r;
    if (r >= 2 * h) {
      EXPECT_NEAR(acc[0].x(), -0.7 / (r * r), 1e-14 * 0.7 / (r * r));
    }
    // Reaction on the gas particle.
    EXPECT_NEAR(ax[0] * 0.7, -acc[0].x() * 1e-6, 1e-13 * std::abs(acc[0].x() * 1e-6));
  }
}

TEST(PointMassGas, ShellTheoremInsideUniformSphere) {
  // A star inside a uniform gas sphere (lattice, 10^4) feels a = -G M r / R^3: 1 % tolerance for
  // the ragged lattice surface and the softening (same budget as the potential test).
  const double dx = 0.075;
  const test::Gas g = test::lattice_sphere(dx, 1.0, 1.0);
  const double R = std::cbrt(3.0 * static_cast<double>(g.size()) / (4 * 3.14159265358979)) * dx;
  for (const double r : {0.3, 0.5, 0.7}) {
    std::vector<Vec3> pos{Vec3(r / std::sqrt(3.0), r / std::sqrt(3.0), r / std::sqrt(3.0))};
    std::vector<double> pm{1e-3};
    std::vector<double> ax(g.size(), 0.0), ay(g.size(), 0.0), az(g.size(), 0.0);
    std::vector<Vec3> acc{Vec3::Zero()};
    point_mass_gas_forces(g.view(), PointView::of(pos, pm), TreeOptions{},
                          {ax.data(), ay.data(), az.data()}, {acc.data()});
    const double expected = r / (R * R * R);
    EXPECT_NEAR(acc[0].norm(), expected, 1e-2 * expected) << r;
    EXPECT_GT(-acc[0].dot(pos[0]), 0.0);  // towards the centre
  }
}

}  // namespace
}  // namespace orbita::gravity
