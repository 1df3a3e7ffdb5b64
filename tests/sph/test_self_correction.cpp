// The Dehnen & Aly (2012, sec. 5.1) self-contribution correction in the solver:
// rho_i = sum_j m_j W(r_ij, h_i) - eps m_i W(0, h_i). The scene key, an independent brute-force
// sum, Omega as the exact derivative of the corrected rho (the energy equation's consistency),
// and momentum and energy conservation with the correction on. Lattice accuracy is in
// test_lattice_density.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <unordered_map>

#include "disordered_box.hpp"
#include "orbita/core/config.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sph/hydro.hpp"
#include "orbita/sph/setups.hpp"

namespace orbita::sph {
namespace {

kernels::SelfCorrection parse(const std::string& toml) {
  Config c = Config::parse(toml, "scene.toml");
  const auto s = read_options(c.root(), 3).self_correction;
  c.finish();  // problems are reported together, at the end
  return s;
}

TEST(SelfCorrection, SceneKey) {
  EXPECT_EQ(parse("[sph]\nkernel = \"wendland_c2\"\n"), kernels::SelfCorrection::automatic);
  EXPECT_EQ(parse("[sph]\nkernel = \"wendland_c4\"\nself_correction = \"dehnen_aly\"\n"),
            kernels::SelfCorrection::dehnen_aly);
  EXPECT_EQ(parse("[sph]\nself_correction = \"none\"\n"), kernels::SelfCorrection::none);
  EXPECT_EQ(parse("[sph]\nself_correction = \"auto\"\n"), kernels::SelfCorrection::automatic);
  for (const char* bad : {"[sph]\nself_correction = \"dehnen\"\n",
                          "[sph]\nkernel = \"cubic\"\nself_correction = \"dehnen_aly\"\n",
                          "[sph]\nself_correction = true\n"}) {
    try {
      parse(bad);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "sph.self_correction") << e.what();
    }
  }
}

TEST(SelfCorrection, EpsilonIsDehnenAlysFit) {
  // eps = e0 (N_H/100)^(-p) with Dehnen & Aly's (2012, sec. 5.1) constants: at N_H = 100 it is
  // e0 itself, at 200 e0 2^-p. Pinned to round-off so that a mistyped constant fails here, not
  // only through the 0.1 % density bounds (which a 10 % error in eps would still pass).
  struct Fit {
    kernels::KernelKind k;
    double e0, p;
  };
  for (const Fit& f : {Fit{kernels::KernelKind::wendland_c2, 0.0294, 0.977},
                       Fit{kernels::KernelKind::wendland_c4, 0.01216, 1.579},
                       Fit{kernels::KernelKind::wendland_c6, 0.0116, 2.236}}) {
    EXPECT_NEAR(kernels::dehnen_aly_epsilon(f.k, 100.0), f.e0, 1e-15) << kernels::kernel_name(f.k);
    EXPECT_NEAR(kernels::dehnen_aly_epsilon(f.k, 200.0), f.e0 * std::pow(2.0, -f.p), 1e-15);
  }
  EXPECT_EQ(kernels::dehnen_aly_epsilon(kernels::KernelKind::cubic, 100.0), 0.0);
  // N_H = (4 pi / 3) (R eta)^3: C2 (R = 2) at eta = 1.3 has 73.6 neighbours.
  EXPECT_NEAR(kernels::neighbours_in_support(2.0, 1.3), 4.0 * M_PI / 3.0 * 2.6 * 2.6 * 2.6, 1e-12);
}

TEST(SelfCorrection, EpsilonPerModeKernelAndDimension) {
  // auto: on for the Wendland kernels in 3D only; explicit dehnen_aly elsewhere is an error.
  const double eps = kernels::dehnen_aly_epsilon(kernels::KernelKind::wendland_c2,
                                                 kernels::neighbours_in_support(2.0, 1.3));
  EXPECT_EQ(kernels::self_correction_epsilon(kernels::SelfCorrection::automatic,
                                             kernels::KernelKind::wendland_c2, 3, 2.0, 1.3),
            eps);
  EXPECT_EQ(kernels::self_correction_epsilon(kernels::SelfCorrection::dehnen_aly,
                                             kernels::KernelKind::wendland_c2, 3, 2.0, 1.3),
            eps);
  EXPECT_EQ(kernels::self_correction_epsilon(kernels::SelfCorrection::automatic,
                                             kernels::KernelKind::wendland_c2, 2, 2.0, 1.3),
            0.0);
  EXPECT_EQ(kernels::self_correction_epsilon(kernels::SelfCorrection::automatic,
                                             kernels::KernelKind::cubic, 3, 2.0, 1.2),
            0.0);
  EXPECT_EQ(kernels::self_correction_epsilon(kernels::SelfCorrection::none,
                                             kernels::KernelKind::wendland_c6, 3, 2.0, 1.6),
            0.0);
  EXPECT_THROW(kernels::self_correction_epsilon(kernels::SelfCorrection::dehnen_aly,
                                                kernels::KernelKind::wendland_c2, 2, 2.0, 1.3),
               InputError);
  EXPECT_THROW(kernels::self_correction_epsilon(kernels::SelfCorrection::dehnen_aly,
                                                kernels::KernelKind::quintic, 3, 3.0, 1.0),
               InputError);
  // C6 at eta 0.6 has N_H = 7: eps = 3.8 would make the self term negative.
  EXPECT_THROW(kernels::self_correction_epsilon(kernels::SelfCorrection::automatic,
                                                kernels::KernelKind::wendland_c6, 3, 2.0, 0.6),
               InputError);
  SphOptions o;
  o.dim = 2;
  o.kernel = kernels::KernelKind::wendland_c4;
  o.self_correction = kernels::SelfCorrection::dehnen_aly;
  EXPECT_THROW(make_hydro(o, Box{}), InputError);  // the setup's dimension decides
}

SphOptions wendland_c2(kernels::SelfCorrection mode) {
  SphOptions o;
  o.kernel = kernels::KernelKind::wendland_c2;
  o.eta = 1.3;  // Phantom's default for C2
  o.self_correction = mode;
  return o;
}

// Direct O(N^2) minimum-image sum at h, with the self term weighted by 1 - eps.
double brute_rho(const GasState& g, const Box& b, std::size_t i, double h, double eps) {
  using W = kernels::Kernel<kernels::WendlandC2Kernel, 3>;
  double rho = 0;
  for (std::size_t j = 0; j < g.size(); ++j) {
    const double dx = b.separation(0, g.x[i] - g.x[j]), dy = b.separation(1, g.y[i] - g.y[j]),
                 dz = b.separation(2, g.z[i] - g.z[j]);
    rho += g.m[j] * W::W(std::sqrt(dx * dx + dy * dy + dz * dz), h);
  }
  return rho - eps * g.m[i] * W::W(0.0, h);
}

TEST(SelfCorrection, SolverDensityAndOmegaAgainstBruteForce) {
  // For each particle: rho_i equals the brute-force corrected sum at the solver's h_i (summation
  // order only: 1e-13 relative); h_i solves rho = m (eta/h)^3 (h tolerance 1e-12, so rho to
  // ~1e-11); Omega_i = 1 + h/(3 rho) d rho/dh by a central difference of the brute-force sum
  // (step 1e-5 h: truncation ~(1e-5)^2, round-off ~1e-16 / 1e-5 = 1e-11 of d rho/dh; bound 1e-8
  // on Omega ~ 1). The correction moves Omega by eps m W(0, h)/rho = 0.0076 here.
  for (kernels::SelfCorrection mode :
       {kernels::SelfCorrection::dehnen_aly, kernels::SelfCorrection::none}) {
    SphOptions o = wendland_c2(mode);
    o.h_tolerance = 1e-12;
    InitialConditions ic = test::disordered_box(o, 500, 11);
    std::unique_ptr<Hydro> hydro = make_hydro(o, ic.box);
    GasState g = ic.gas;
    hydro->density(g);
    const double eps =
        mode == kernels::SelfCorrection::none
            ? 0.0
            : kernels::dehnen_aly_epsilon(o.kernel, kernels::neighbours_in_support(2.0, o.eta));
    double shift = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double h = g.h[i];
      EXPECT_NEAR(g.rho[i] / brute_rho(g, ic.box, i, h, eps), 1.0, 1e-13) << i;
      EXPECT_NEAR(g.m[i] * std::pow(o.eta / h, 3) / g.rho[i], 1.0, 1e-10) << i;
      const double dh = 1e-5 * h;
      const double drho =
          (brute_rho(g, ic.box, i, h + dh, eps) - brute_rho(g, ic.box, i, h - dh, eps)) / (2 * dh);
      EXPECT_NEAR(g.omega[i], 1.0 + h / (3.0 * g.rho[i]) * drho, 1e-8) << i;
      using W = kernels::Kernel<kernels::WendlandC2Kernel, 3>;
      shift = std::max(shift, eps * g.m[i] * W::W(0.0, h) / g.rho[i]);
    }
    if (mode == kernels::SelfCorrection::dehnen_aly) {
      EXPECT_GT(shift, 5e-3);
    }
  }
}

// d rho_i/dt along the motion (x + v dt, h re-solved) by central differences of the solver's
// own density, against the solver's -rho_i div v_i (Price 2012, eq. 40, with Omega). The energy
// equation du/dt = -(P/rho) div v is the first law only if this holds, i.e. if Omega is the
// derivative of the rho the solver uses. Returns max |difference| / max |d rho/dt|.
double continuity_mismatch(kernels::SelfCorrection mode) {
  SphOptions o = wendland_c2(mode);
  o.h_tolerance = 1e-12;
  o.viscosity = false;
  o.conductivity = false;
  InitialConditions ic = test::disordered_box(o, 500, 13);
  std::unique_ptr<Hydro> hydro = make_hydro(o, ic.box);
  GasState g = ic.gas;
  hydro->density(g);
  hydro->forces(g);
  auto moved = [&](double dt) {
    GasState s = g;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.x[i] = ic.box.wrap(0, s.x[i] + dt * s.vx[i]);
      s.y[i] = ic.box.wrap(1, s.y[i] + dt * s.vy[i]);
      s.z[i] = ic.box.wrap(2, s.z[i] + dt * s.vz[i]);
    }
    make_hydro(o, ic.box)->density(s);
    std::unordered_map<std::uint64_t, double> rho;
    for (std::size_t i = 0; i < s.size(); ++i) rho[s.id[i]] = s.rho[i];
    return rho;
  };
  const double dt = 1e-5;
  auto plus = moved(dt), minus = moved(-dt);
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double fd = (plus[g.id[i]] - minus[g.id[i]]) / (2 * dt);
    worst = std::max(worst, std::abs(fd + g.rho[i] * g.divv[i]));
    scale = std::max(scale, std::abs(fd));
  }
  return worst / scale;
}

TEST(SelfCorrection, OmegaMakesContinuityExact) {
  // Central difference with dt = 1e-5 (|v| dt = 3e-5 of the spacing): truncation ~(|div v| dt)^2
  // ~ 1e-9, round-off 1e-11 rho / 1e-5 ~ 1e-6 of d rho/dt at most; bound 1e-5. An Omega without
  // the correction's d rho/dh term would be off by ~0.8 % (previous test) and fail by 100x.
  EXPECT_LT(continuity_mismatch(kernels::SelfCorrection::dehnen_aly), 1e-5);
  EXPECT_LT(continuity_mismatch(kernels::SelfCorrection::none), 1e-5);
}

// Net force / sum |m a| at the start and the worst relative energy error over `steps` inviscid
// leapfrog steps of Courant factor `courant`, for Wendland C2 on the disordered box.
struct Budget {
  double net_force, energy;
};
Budget conservation(kernels::SelfCorrection mode, double courant, int steps) {
  SphOptions o = wendland_c2(mode);
  o.viscosity = false;
  o.conductivity = false;
  o.integrator.courant = courant;
  sim::GasSystem sim({o}, test::disordered_box(o, 864, 5));
  const double net = test::net_force_fraction(sim.gas());
  const double E0 = sim.conserved().total();
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    sim.step(1e9);
    worst = std::max(worst, std::abs(sim.conserved().total() / E0 - 1.0));
  }
  return {net, worst};
}

TEST(SelfCorrection, MomentumAndEnergyConserved) {
  // The self term has no gradient: pair forces stay antisymmetric, net force at round-off
  // (1e-13 of sum |m a|, as in test_conservation.cpp; measured 8e-17). Energy: the correction
  // must not degrade conservation; measured with it 1.20e-4 at courant 0.3 and 1.11e-5 at 0.15
  // (off: 1.21e-4, 1.11e-5). Bounds: within 10 % of the uncorrected error, and at least the 4x of
  // a second-order integrator on halving the step. (This is not the sharp test of Omega: an
  // Omega without the correction's d rho/dh term moves the energy error by only 2 % over these
  // 40 steps, while OmegaMakesContinuityExact fails by 860x; both Omega tests catch it.)
  const Budget on = conservation(kernels::SelfCorrection::dehnen_aly, 0.3, 40);
  const Budget off = conservation(kernels::SelfCorrection::none, 0.3, 40);
  const Budget half = conservation(kernels::SelfCorrection::dehnen_aly, 0.15, 80);
  std::printf("wendland_c2 energy error: corrected %.3e (courant 0.3), %.3e (0.15); none %.3e\n",
              on.energy, half.energy, off.energy);
  EXPECT_LE(on.net_force, 1e-13);
  EXPECT_NEAR(on.energy / off.energy, 1.0, 0.1);
  EXPECT_LT(half.energy, on.energy / 4.0);
}

TEST(SelfCorrection, RemovesTheWendlandBiasOnAGlass) {
  // Dehnen & Aly fitted eps on glasses: on a 1000-point C2 glass at eta 1.3 (relaxed with C2,
  // seed 1) the mean density error falls from +7.7e-3 to +3.8e-5 (2744 points: +7.7e-3 ->
  // +3.9e-6; C4 +2.5e-3 -> +6.3e-4, C6 +1.7e-3 -> +5.0e-4). Bounds: 0.1 % corrected,
  // and the uncorrected bias above 0.5 % (so the test fails if the correction is not applied).
  const SphOptions on = wendland_c2(kernels::SelfCorrection::automatic);
  UniformParams p;
  p.n_particles = 1000;
  p.lattice = LatticeType::glass;
  const InitialConditions glass = uniform_setup(p, on);
  auto mean_error = [&](const SphOptions& o) {
    sim::GasSystem sim({o}, glass);
    double sum = 0;
    for (std::size_t i = 0; i < sim.gas().size(); ++i) sum += sim.gas().rho[i] / p.rho - 1.0;
    return sum / static_cast<double>(sim.gas().size());
  };
  const double corrected = mean_error(on),
               raw = mean_error(wendland_c2(kernels::SelfCorrection::none));
  std::printf("C2 glass mean density error: %.3e corrected, %.3e uncorrected\n", corrected, raw);
  EXPECT_LT(std::abs(corrected), 1e-3);
  EXPECT_GT(raw, 5e-3);
}

TEST(SelfCorrection, NoneAndAutoWithoutFitAreBitForBit) {
  // eps = 0 skips the correction branch entirely: "auto" for the cubic kernel (no fit) and for
  // C2 in 2D give exactly the densities of "none", in every h mode.
  for (HMode hm : {HMode::adaptive, HMode::global, HMode::evolved})
    for (int dim : {2, 3}) {
      SphOptions a = wendland_c2(kernels::SelfCorrection::automatic),
                 b = wendland_c2(kernels::SelfCorrection::none);
      if (dim == 3) a.kernel = b.kernel = kernels::KernelKind::cubic;
      a.h_mode = b.h_mode = hm;
      UniformParams p;
      p.dim = dim;
      p.n_particles = dim == 2 ? 400 : 500;
      if (dim == 2) {
        p.box.lo[2] = p.box.hi[2] = 0;
        p.box.periodic[2] = false;
      }
      p.lattice = LatticeType::cubic;
      InitialConditions ic = uniform_setup(p, a);
      for (std::size_t i = 0; i < ic.gas.size(); ++i) ic.gas.vx[i] = 0.1 * std::sin(7.0 * i);
      sim::GasSystem sa({a}, ic), sb({b}, ic);
      sa.step(1e9);
      sb.step(1e9);
      for (std::size_t i = 0; i < sa.gas().size(); ++i) {
        ASSERT_EQ(sa.gas().rho[i], sb.gas().rho[i]);
        ASSERT_EQ(sa.gas().omega[i], sb.gas().omega[i]);
      }
    }
}

TEST(SelfCorrection, FixedHModesSubtractTheSelfTerm) {
  // Global and evolved h: Omega = 1 and rho is the sum minus eps m W(0, h) at the same h, so the
  // corrected and uncorrected densities of one configuration differ by exactly that (round-off
  // of the subtraction: 1e-14 relative). Global h with h0 set: eps follows h0 / <m>^(1/3).
  for (HMode hm : {HMode::global, HMode::evolved}) {
    SphOptions on = wendland_c2(kernels::SelfCorrection::dehnen_aly),
               off = wendland_c2(kernels::SelfCorrection::none);
    on.h_mode = off.h_mode = hm;
    if (hm == HMode::global) on.h0 = off.h0 = 0.2;
    InitialConditions ic = test::disordered_box(on, 500, 17);
    GasState a = ic.gas, b = ic.gas;
    make_hydro(on, ic.box)->density(a);
    make_hydro(off, ic.box)->density(b);
    const double mean_m = ic.gas.m[0];  // equal masses
    const double eta = hm == HMode::global ? 0.2 / std::cbrt(mean_m) : on.eta;
    const double eps =
        kernels::dehnen_aly_epsilon(on.kernel, kernels::neighbours_in_support(2.0, eta));
    using W = kernels::Kernel<kernels::WendlandC2Kernel, 3>;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.id[i], b.id[i]);
      ASSERT_EQ(a.h[i], b.h[i]);
      EXPECT_NEAR(a.rho[i], b.rho[i] - eps * a.m[i] * W::W(0.0, a.h[i]), 1e-14 * b.rho[i]);
      EXPECT_EQ(a.omega[i], 1.0);
    }
  }
}

}  // namespace
}  // namespace orbita::sph
