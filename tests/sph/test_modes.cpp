// The lecture's choices (global h, non-conservative force, forward Euler), evolved h, the
// viscosity switches and the isothermal equation of state, each on a problem with a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "orbita/analysis/riemann.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

double sod_l1(SphOptions o, double n = 900) {
  o.eos.gamma = 1.4;
  SodParams p;
  p.n_particles = n;
  sim::GasSystem sim({o}, sod_setup(p, o));
  sim.run_to(0.2);
  const analysis::ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  double l1 = 0;
  int count = 0;
  for (std::size_t i = 0; i < sim.gas().size(); ++i) {
    const double x = sim.gas().x[i];
    if (std::abs(x) > 0.5) continue;
    l1 += std::abs(sim.gas().rho[i] - ex.sample(x / 0.2).rho);
    ++count;
  }
  return l1 / count;
}

TEST(Modes, EvolvedSmoothingLengthSod) {
  // dh/dt = -h/(d rho) drho/dt keeps h close to eta (m/rho)^(1/d) while the flow is smooth but
  // is not re-synchronised at shocks; measured L1 = 4.7e-3 vs 3.5e-3 adaptive; bound 0.01.
  SphOptions o;
  o.h_mode = HMode::evolved;
  const double l1 = sod_l1(o);
  std::printf("Sod, evolved h: L1 = %.4f\n", l1);
  EXPECT_LT(l1, 0.01);
}

TEST(Modes, LectureGlobalHSod) {
  // One h for all particles (h = h0/<rho>), sized by the mean density: h is 2x too small in the
  // rarefied right state and too large on the left, so the solution is much less accurate:
  // measured L1 = 0.049, 14x the adaptive-h error; bound 0.07, and worse than adaptive.
  SphOptions o;
  o.h_mode = HMode::global;
  const double l1 = sod_l1(o);
  std::printf("Sod, lecture global h: L1 = %.4f\n", l1);
  EXPECT_LT(l1, 0.07);
  EXPECT_GT(l1, sod_l1(SphOptions{}));
}

TEST(Modes, LectureForceAndEulerSod) {
  // The lecture's force form with forward Euler still captures the shock (measured L1 = 4.6e-3
  // with courant 0.3; the step is small enough for Euler's O(dt) error); bound 0.01.
  SphOptions o;
  o.force = ForceForm::lecture;
  o.integrator.type = IntegratorType::euler;
  const double l1 = sod_l1(o);
  std::printf("Sod, lecture force + Euler: L1 = %.4f\n", l1);
  EXPECT_LT(l1, 0.01);
}

TEST(Modes, ViscositySwitchesStillCaptureTheShock) {
  // Both switches raise alpha at the shock; Sod must stay within the standard 0.01
  // (measured 4.3e-3 Morris-Monaghan, 4.1e-3 Cullen-Dehnen).
  for (ViscositySwitch sw : {ViscositySwitch::morris_monaghan, ViscositySwitch::cullen_dehnen}) {
    SphOptions o;
    o.av_switch = sw;
    o.alpha_min = 0.0;
    o.alpha_max = 1.0;
    const double l1 = sod_l1(o);
    std::printf("Sod, switch %d: L1 = %.4f\n", static_cast<int>(sw), l1);
    EXPECT_LT(l1, 0.01);
  }
}

TEST(Modes, CullenDehnenSwitchStaysOffInSmoothFlow) {
  // Gresho vortex: no shocks; alpha should stay near alpha_min = 0 while constant viscosity
  // keeps alpha = 1 everywhere. After t = 0.1 the mean alpha is required below 0.1
  // (measured 3e-4; Cullen & Dehnen 2010 report alpha ~ 1e-2 in shear flows).
  SphOptions o;
  o.kernel = kernels::KernelKind::quintic;
  o.eta = 1.0;
  o.av_switch = ViscositySwitch::cullen_dehnen;
  o.conductivity = false;
  GreshoParams p;
  p.n_particles = 1600;
  sim::GasSystem sim({o}, gresho_setup(p, o));
  sim.run_to(0.1);
  double mean = 0;
  for (double a : sim.gas().alpha) mean += a;
  mean /= static_cast<double>(sim.gas().size());
  std::printf("Gresho, Cullen-Dehnen mean alpha at t = 0.1: %.4f\n", mean);
  EXPECT_LT(mean, 0.1);
}

TEST(Modes, IsothermalSoundSpeed) {
  // A small-amplitude 1D sound wave in isothermal gas (c_s = 1) on a periodic unit interval:
  // a standing wave v = A sin(2 pi x) has its velocity node pattern oscillating at omega = 2 pi
  // c_s. Starting from a velocity perturbation the kinetic energy first vanishes at
  // t = 1/(4 c_s) = 0.25 (quarter period). Measured 0.2497 at 200 particles (SPH sound
  // speed is accurate to O((dx/lambda)^2)); bound 1 %.
  SphOptions o;
  o.viscosity = false;
  o.eos.type = EosType::isothermal;
  o.eos.cs = 1.0;
  UniformParams p;
  p.dim = 1;
  p.n_particles = 200;
  p.box = Box{{0, 0, 0}, {1, 0, 0}, {true, false, false}};
  InitialConditions ic = uniform_setup(p, o);
  for (std::size_t i = 0; i < ic.gas.size(); ++i)
    ic.gas.vx[i] = 1e-4 * std::sin(2 * std::numbers::pi * ic.gas.x[i]);
  sim::GasSystem sim({o}, std::move(ic));
  double prev = sim.conserved().kinetic, prev_t = 0;
  double t_min = -1;
  while (sim.time() < 0.4) {
    sim.step(0.4);
    const double k = sim.conserved().kinetic;
    if (k > prev && t_min < 0) t_min = prev_t;
    prev = k;
    prev_t = sim.time();
  }
  std::printf("isothermal wave: kinetic minimum at t = %.4f (exact 0.25)\n", t_min);
  EXPECT_NEAR(t_min, 0.25, 0.0025 + sim.next_dt());
}

}  // namespace
}  // namespace orbita::sph

namespace orbita::sph {
namespace {

double gresho_vphi_l1(ViscositySwitch sw, double t_end) {
  SphOptions o;
  o.kernel = kernels::KernelKind::quintic;
  o.eta = 1.0;
  o.av_switch = sw;
  o.conductivity = false;
  GreshoParams p;
  p.n_particles = 1600;
  sim::GasSystem sim({o}, gresho_setup(p, o));
  sim.run_to(t_end);
  double l1 = 0;
  int n = 0;
  for (std::size_t i = 0; i < sim.gas().size(); ++i) {
    const double x = sim.gas().x[i], y = sim.gas().y[i], r = std::hypot(x, y);
    if (r >= 0.5 || r == 0) continue;
    const double vphi = (-y * sim.gas().vx[i] + x * sim.gas().vy[i]) / r;
    const double want = r < 0.2 ? 5 * r : (r < 0.4 ? 2 - 5 * r : 0.0);
    l1 += std::abs(vphi - want);
    ++n;
  }
  return l1 / n;
}

TEST(Modes, CullenDehnenPreservesTheGreshoVortexBetter) {
  // The vortex is a steady solution; constant alpha = 1 viscosity acts on the shear and
  // spins it down, the switch does not. At t = 0.3 (1600 particles, quintic) the v_phi L1
  // error must be smaller with the switch. Measured 0.092 (constant) vs 0.084 (switch): at
  // 40x40 particles the SPH E0 noise dominates both (Dehnen & Aly 2012 report L1 ~ 0.05-0.1 at
  // this resolution); bound 0.12 on the constant-alpha case.
  const double none = gresho_vphi_l1(ViscositySwitch::none, 0.3);
  const double cd = gresho_vphi_l1(ViscositySwitch::cullen_dehnen, 0.3);
  std::printf("Gresho t = 0.3: L1(v_phi) constant alpha %.4f, Cullen-Dehnen %.4f\n", none, cd);
  EXPECT_LT(cd, none);
  EXPECT_LT(none, 0.12);
}

}  // namespace
}  // namespace orbita::sph
