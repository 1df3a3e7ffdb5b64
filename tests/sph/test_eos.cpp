// Equations of state: pressure formulas and thermodynamic consistency of the sound speed.
#include <gtest/gtest.h>

#include <cmath>

#include "orbita/sph/eos.hpp"

namespace orbita::sph {
namespace {

// c^2 = (dP/drho) at constant entropy. For barotropic laws P(rho) that is the plain derivative;
// for the ideal gas at constant entropy u ~ rho^(gamma-1). Central differences with relative
// step 1e-6 are accurate to ~1e-10; bound 1e-7.
double dPdrho_barotropic(const Eos& e, double rho, double x = 0, double y = 0) {
  const double d = 1e-6 * rho;
  return (e.evaluate(rho + d, 0, x, y).P - e.evaluate(rho - d, 0, x, y).P) / (2 * d);
}

TEST(Eos, AdiabaticIdealGas) {
  Eos e;
  e.type = EosType::adiabatic;
  e.gamma = 1.4;
  const auto r = e.evaluate(2.0, 3.0, 0, 0);
  EXPECT_DOUBLE_EQ(r.P, 0.4 * 2.0 * 3.0);
  // Isentropic derivative: u(rho) = u0 (rho/rho0)^(gamma-1).
  const double d = 2e-6, u0 = 3.0, rho0 = 2.0;
  auto P = [&](double rho) { return e.evaluate(rho, u0 * std::pow(rho / rho0, 0.4), 0, 0).P; };
  EXPECT_NEAR(r.c * r.c, (P(rho0 + d) - P(rho0 - d)) / (2 * d), 1e-7);
  EXPECT_TRUE(e.evolves_u());
}

TEST(Eos, PolytropicAndItsInternalEnergy) {
  Eos e;
  e.type = EosType::polytropic;
  e.gamma = 2.0;
  e.K = 0.25;
  const auto r = e.evaluate(0.8, 123.0, 0, 0);  // u is ignored: it follows from rho
  EXPECT_DOUBLE_EQ(r.P, 0.25 * 0.64);
  EXPECT_NEAR(r.c * r.c, dPdrho_barotropic(e, 0.8), 1e-7);
  // u = P/((gamma-1) rho) makes m u the work of compression, so energy is conserved.
  EXPECT_DOUBLE_EQ(r.u, r.P / 0.8);
  EXPECT_FALSE(e.evolves_u());
}

TEST(Eos, IsothermalAndBarotropic) {
  Eos iso;
  iso.type = EosType::isothermal;
  iso.cs = 0.3;
  EXPECT_DOUBLE_EQ(iso.evaluate(5.0, 1.0, 0, 0).P, 0.09 * 5.0);
  EXPECT_DOUBLE_EQ(iso.evaluate(5.0, 1.0, 0, 0).c, 0.3);
  Eos b;
  b.type = EosType::barotropic;
  b.cs = 0.2;
  b.gamma = 1.4;
  b.rho_crit = 1e-2;
  // P = cs^2 rho [1 + (rho/rho_crit)^(gamma-1)]: isothermal far below rho_crit (the correction
  // is (rho/rho_crit)^(gamma-1) = 4e-3 at rho = 1e-6 rho_crit), ~rho^gamma far above it.
  EXPECT_NEAR(b.evaluate(1e-8, 0, 0, 0).P / (0.04 * 1e-8), 1.0 + std::pow(1e-6, 0.4), 1e-12);
  const double hi1 = b.evaluate(1e4, 0, 0, 0).P, hi2 = b.evaluate(2e4, 0, 0, 0).P;
  EXPECT_NEAR(std::log(hi2 / hi1) / std::log(2.0), 1.4, 1e-2);
  for (double rho : {1e-4, 1e-2, 1.0})
    EXPECT_NEAR(std::pow(b.evaluate(rho, 0, 0, 0).c, 2) / dPdrho_barotropic(b, rho), 1.0, 1e-7);
}

TEST(Eos, LocallyIsothermalProfile) {
  Eos e;
  e.type = EosType::locally_isothermal;
  e.cs = 0.05;
  e.q = 0.25;
  e.r0 = 1.0;
  // c_s(R) = c_s0 (R/r0)^(-q) with the cylindrical radius R = sqrt(x^2 + y^2).
  EXPECT_DOUBLE_EQ(e.evaluate(1.0, 0, 1.0, 0.0).c, 0.05);
  EXPECT_NEAR(e.evaluate(1.0, 0, 0.0, 16.0).c, 0.05 / 2.0, 1e-15);
  EXPECT_NEAR(e.evaluate(2.0, 0, 3.0, 4.0).P, 2.0 * std::pow(0.05 * std::pow(5.0, -0.25), 2),
              1e-15);
}

}  // namespace
}  // namespace orbita::sph
