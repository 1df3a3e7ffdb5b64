// Kelvin-Helmholtz: the SPH growth rate of the v_y mode against the linear theory of the layer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "orbita/analysis/shear_layer.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double k2 = 4 * kPi;  // the seeded mode, two wavelengths across the unit box

TEST(KelvinHelmholtz, LinearGrowthRateOfTheSmoothLayer) {
  // McNally, Lyra & Passy (2012) smooth layer (L = 0.025, A = 0.01, P = 2.5, gamma = 5/3) with
  // the scene's scheme (M6 quintic, eta = 1.0, Cullen-Dehnen switch, artificial conductivity)
  // on 4200 particles (65 x 64 hexagonal: spacing 0.016 = 0.6 L). The v_y mode amplitude M(t)
  // (McNally eqs. 10-13) is fitted by ln M = a + sigma t over 0.5 <= t <= 1.0: after the seeded
  // field (uniform in y, not the eigenfunction) has shed its non-growing part (~1.5 e-folds),
  // before M reaches ~0.05 where the billows turn nonlinear. Linear theory for the same
  // profile: sigma = 2.819 (shear_layer_frequency). Tolerance 10 %: the fitted rate moves by
  // ~4 % with the window (the growing mode beats against the seed's non-growing remainder,
  // which rotates at a different phase speed), and the dissipation terms widen the ramp during
  // the run. Measured: +3.5 % here (16422 particles: +4.6 %; window 0.6-1.1: -3.8 %, -1.2 %),
  // 35 s of CPU (17 s on 2 threads).
  SphOptions o;
  o.kernel = kernels::KernelKind::quintic;
  o.eta = 1.0;
  o.av_switch = ViscositySwitch::cullen_dehnen;
  o.conductivity = true;
  o.eos.type = EosType::adiabatic;
  o.eos.gamma = 5.0 / 3.0;
  KelvinHelmholtzParams p;
  p.n_particles = 4096;
  p.amplitude = 0.01;
  p.smoothing = 0.025;
  analysis::ShearLayer theory;
  theory.smoothing = p.smoothing;
  const double want = analysis::shear_layer_frequency(theory, k2).imag();
  sim::GasSystem sim({o}, kelvin_helmholtz_setup(p, o));
  sim.run_to(0.5);
  double st = 0, sl = 0, stt = 0, stl = 0;
  int n = 0;
  for (double t = 0.5; t < 1.0 + 1e-9; t += 0.05) {
    sim.run_to(t);
    const double lnM = std::log(kh_mode_amplitude(sim.gas(), k2, 0.25, 0.75));
    st += t;
    sl += lnM;
    stt += t * t;
    stl += t * lnM;
    ++n;
  }
  const double sigma = (n * stl - st * sl) / (n * stt - st * st);
  std::printf("KH growth rate: SPH %.4f, linear theory %.4f (%+.1f %%), %zu particles\n", sigma,
              want, 100 * (sigma / want - 1), sim.gas().size());
  EXPECT_NEAR(sigma / want, 1.0, 0.10);
}

}  // namespace
}  // namespace orbita::sph
