// Radial profile data of centred runs (radial_profile.hpp): binned means of known fields, the
// centre of collapses, and the analytic lines (Sedov-Taylor, the self-similar toy star).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "orbita/analysis/sedov.hpp"
#include "orbita/analysis/toy_star.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/maps/radial_profile.hpp"

namespace orbita::maps {
namespace {

constexpr double kGamma = 5.0 / 3.0;

io::Dataset dataset(const std::string& name, Dimension d, int components,
                    std::vector<double> values) {
  io::Dataset out;
  out.info.name = name;
  out.info.dim = d;
  out.components = components;
  out.values = std::move(values);
  return out;
}

// n^3 particles on the cubic lattice of [-0.5, 0.5)^3 plus `offset`: rho = 1, P = 2/3, moving
// homologously v = a (r - offset) + bulk; the scene is a sedov (or `setup`) run at time t.
io::Snapshot lattice_snapshot(int n, double t, double a, const std::string& setup = "sedov",
                              std::array<double, 3> offset = {0, 0, 0},
                              std::array<double, 3> bulk = {0, 0, 0}) {
  const std::size_t count = std::size_t(n) * n * n;
  std::vector<double> x(3 * count), v(3 * count), m(count, 1.0 / double(count)), rho(count, 1.0),
      P(count, 2.0 / 3.0), u(count, 1.0);
  std::size_t q = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k, ++q) {
        const double r[3] = {-0.5 + (i + 0.5) / n, -0.5 + (j + 0.5) / n, -0.5 + (k + 0.5) / n};
        for (int c = 0; c < 3; ++c) {
          x[3 * q + c] = r[c] + offset[c];
          v[3 * q + c] = a * r[c] + bulk[c];
        }
      }
  io::Snapshot s;
  s.time = t;
  s.units = UnitSystem::code();
  s.parameters = {{"setup.type", "\"" + setup + "\""},
                  {"eos.gamma", "1.6666666666666667"},
                  {"setup.energy", "1.0"},
                  {"setup.rho", "1.0"},
                  {"setup.pressure", "1e-5"}};
  s.gas.count = count;
  s.gas.fields = {dataset("Coordinates", dim::length, 3, x),
                  dataset("Velocities", dim::velocity, 3, v),
                  dataset("Masses", dim::mass, 1, m),
                  dataset("Density", dim::density, 1, rho),
                  dataset("Pressure", dim::pressure, 1, P),
                  dataset("InternalEnergy", dim::specific_energy, 1, u)};
  return s;
}

TEST(RadialProfile, UniformLatticeMeansAreTheLatticeValues) {
  // 24^3 particles at rho = 1, P = 2/3, v = 0.3 r: every bin's mean density is 1, its mean
  // radial velocity 0.3 times its mean radius, its entropy P / rho^gamma = 2/3 (shown as log10
  // for sedov), to rounding (1e-12). No analytic line at t = 0.
  const io::Snapshot s = lattice_snapshot(24, 0.0, 0.3);
  ASSERT_TRUE(is_centred_run(s));
  const auto p = radial_profile(s);
  const char* titles[4] = {"Density", "Radial velocity", "Pressure", "Entropy"};
  for (int q = 0; q < 4; ++q) {
    EXPECT_EQ(p[q].title, titles[q]);
    EXPECT_EQ(p[q].x_label, "radius r [L]");
    EXPECT_EQ(p[q].x.size(), 24u * 24u * 24u);  // fewer than max_points: every particle
    EXPECT_TRUE(p[q].ex_x.empty());
    // 2 n^(1/3) = 48 bins over [0, 0.83]: the innermost, inside the first lattice shell
    // (r = 0.036), are empty
    EXPECT_LE(p[q].mean_x.size(), 48u) << titles[q];
    EXPECT_GE(p[q].mean_x.size(), 45u) << titles[q];
  }
  EXPECT_EQ(p[0].y_label, "density rho [L^-3 M]");
  EXPECT_EQ(p[1].y_label, "radial velocity v_r [L T^-1]");
  EXPECT_EQ(p[3].y_label, "log10 entropy A = P / rho^(5/3) [L^4 M^-2/3 T^-2]");
  for (std::size_t k = 0; k < p[0].mean_x.size(); ++k) {
    EXPECT_NEAR(p[0].mean_y[k], 1.0, 1e-12);
    EXPECT_NEAR(p[1].mean_y[k], 0.3 * p[1].mean_x[k], 1e-12);
    EXPECT_NEAR(p[2].mean_y[k], 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(p[3].mean_y[k], std::log10(2.0 / 3.0), 1e-12);
  }
  // Every particle's radial velocity: v . r / |r| = 0.3 |r|.
  for (std::size_t i = 0; i < p[1].x.size(); ++i) ASSERT_NEAR(p[1].y[i], 0.3 * p[1].x[i], 1e-12);
  // Subsampled points, the mean still over every particle.
  const auto sub = radial_profile(s, {1000, 0});
  EXPECT_EQ(sub[0].x.size(), (13824u + 13) / 14);  // every 14th: ceil(13824 / 1000)
  EXPECT_EQ(sub[0].mean_y, p[0].mean_y);
}

TEST(RadialProfile, SedovLineIsTheSedovTaylorSolution) {
  const io::Snapshot s = lattice_snapshot(16, 0.05, 0.0);
  const auto p = radial_profile(s);
  const analysis::SedovTaylor st(kGamma, 3, 1.0, 1.0);
  ASSERT_GT(p[0].ex_x.size(), 900u);
  EXPECT_EQ(p[0].exact_name, "Sedov-Taylor solution");
  double peak = 0;
  for (std::size_t k = 0; k < p[0].ex_x.size(); ++k) {
    const analysis::Primitive e = st.sample(p[0].ex_x[k], 0.05);
    EXPECT_DOUBLE_EQ(p[0].ex_y[k], e.rho);
    peak = std::max(peak, p[0].ex_y[k]);
  }
  EXPECT_NEAR(peak, 4.0, 0.05);  // (gamma + 1) / (gamma - 1) behind the shock
  // A scene without the setup's energy (an older run): no line, the profile still drawn.
  io::Snapshot old = s;
  old.parameters.erase("setup.energy");
  EXPECT_TRUE(radial_profile(old)[0].ex_x.empty());
  EXPECT_FALSE(radial_profile(old)[0].mean_x.empty());
  // Beyond the shock the line is the undisturbed gas at the setup's pressure: log10 of
  // 1e-5 / 1^gamma for the entropy.
  EXPECT_NEAR(p[3].ex_y.back(), -5.0, 1e-12);
  // The entropy diverges at the centre: on its log10 axis the line keeps to within a decade
  // above the particles.
  const double hi = *std::max_element(p[3].y.begin(), p[3].y.end());
  for (double y : p[3].ex_y) EXPECT_LE(y, hi + 1.0);
}

// A 1D toy star snapshot at time t: n particles carrying the self-similar solution (A0 = 0.05,
// K = 0.25, nu = 1, R = 1), rho and v from toy_star_state, P = K rho^2.
io::Snapshot toy_star_snapshot(double t, int n) {
  const analysis::ToyStarState st = analysis::toy_star_state(0.05, 0.25, 1.0, 1.0, t);
  const double R = st.radius();
  std::vector<double> x(3 * n, 0.0), v(3 * n, 0.0), rho(n), P(n);
  for (int i = 0; i < n; ++i) {
    x[3 * i] = -R + 2 * R * (i + 0.5) / n;
    v[3 * i] = st.velocity(x[3 * i]);
    rho[i] = st.density(x[3 * i]);
    P[i] = 0.25 * rho[i] * rho[i];
  }
  io::Snapshot s;
  s.time = t;
  s.domain.dim = 1;
  s.parameters = {{"setup.type", "\"toy_star\""}, {"eos.type", "\"polytropic\""},
                  {"eos.gamma", "2.0"},           {"eos.K", "0.25"},
                  {"external.nu", "1.0"},         {"setup.amplitude", "0.05"},
                  {"setup.radius", "1.0"}};
  s.gas.count = std::size_t(n);
  s.gas.fields = {
      dataset("Coordinates", dim::length, 3, x), dataset("Velocities", dim::velocity, 3, v),
      dataset("Density", dim::density, 1, rho), dataset("Pressure", dim::pressure, 1, P)};
  return s;
}

TEST(RadialProfile, ToyStarStateConservesMassAndBreathes) {
  // Mass 4/3 H^(3/2) C^(-1/2) is the equilibrium's 4/3 C0 R^3 at every time (to 1e-12: H follows
  // from C by it); after one period A is back at A0 (RK4 with 1e-4 steps: 1e-6); without a
  // perturbation the star stays in equilibrium.
  const double K = 0.25, nu = 1.0, R = 1.0, C0 = nu * nu / (4 * K);
  for (double t : {0.0, 0.7, 2.3, 5.0}) {
    const analysis::ToyStarState st = analysis::toy_star_state(0.05, K, nu, R, t);
    EXPECT_NEAR(4.0 / 3 * std::pow(st.H, 1.5) / std::sqrt(st.C), 4.0 / 3 * C0 * R * R * R, 1e-12);
  }
  const double period = analysis::toy_star_period(0.05, K, nu);
  EXPECT_NEAR(analysis::toy_star_state(0.05, K, nu, R, period).A, 0.05, 1e-6);
  const analysis::ToyStarState eq = analysis::toy_star_state(0.0, K, nu, R, 3.0);
  EXPECT_NEAR(eq.C, C0, 1e-12);
  EXPECT_NEAR(eq.radius(), R, 1e-12);
}

TEST(RadialProfile, ToyStarParticlesLieOnTheAnalyticLine) {
  const double t = 1.3;
  const auto p = radial_profile(toy_star_snapshot(t, 400));
  EXPECT_EQ(p[0].exact_name, "toy star solution");
  const analysis::ToyStarState st = analysis::toy_star_state(0.05, 0.25, 1.0, 1.0, t);
  // The radius is |x| (1D), and the lines hold rho, A r and K rho^2; the entropy K is flat.
  ASSERT_FALSE(p[0].ex_x.empty());
  for (std::size_t k = 0; k < p[0].ex_x.size(); ++k)
    EXPECT_DOUBLE_EQ(p[0].ex_y[k], st.density(p[0].ex_x[k]));
  for (std::size_t k = 0; k < p[1].ex_x.size(); ++k)
    EXPECT_DOUBLE_EQ(p[1].ex_y[k], st.A * p[1].ex_x[k]);
  for (std::size_t i = 0; i < p[0].x.size(); ++i) {
    EXPECT_NEAR(p[0].y[i], st.density(p[0].x[i]), 1e-12);
    EXPECT_NEAR(p[3].y[i], 0.25, 1e-12);
  }
  // 400 particles, 10 per bin: 40 bins over [0, R], each mean within the bin's spread.
  EXPECT_EQ(p[0].mean_x.size(), 40u);
}

TEST(RadialProfile, CollapsesAreCentredOnTheCentreOfMassInLogRadius) {
  // A lattice cube moved to (0.3, -0.2, 0.1) and drifting at (1, 0, 0) while it contracts at
  // v = -0.5 r: about its centre of mass every particle falls in at v_r = -0.5 r.
  const io::Snapshot s = lattice_snapshot(16, 0.4, -0.5, "evrard", {0.3, -0.2, 0.1}, {1, 0, 0});
  const auto c = profile_centre(s);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->centre_of_mass);
  const double want_x[3] = {0.3, -0.2, 0.1}, want_v[3] = {1, 0, 0};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(c->position[a], want_x[a], 1e-12);
    EXPECT_NEAR(c->velocity[a], want_v[a], 1e-12);
  }
  const auto p = radial_profile(s);
  EXPECT_EQ(p[0].x_label, "log10 radius r [L]");
  EXPECT_EQ(p[0].y_label, "log10 density rho [L^-3 M]");
  EXPECT_TRUE(p[0].ex_x.empty());  // no analytic solution for collapses
  for (std::size_t i = 0; i < p[1].x.size(); ++i)
    ASSERT_NEAR(p[1].y[i], -0.5 * std::pow(10.0, p[1].x[i]), 1e-12);
  for (double y : p[0].mean_y) EXPECT_NEAR(y, 0.0, 1e-12);  // log10 1
  // Logarithmic bins: the mean radii are spaced evenly in log10 r, up to the lattice's shells.
  ASSERT_GE(p[0].mean_x.size(), 10u);
  EXPECT_LT(p[0].mean_x.front(), std::log10(0.06));  // innermost shell: r = 0.054
}

TEST(RadialProfile, OnlyCentredRunsHaveRadialProfiles) {
  for (const char* setup : {"sod", "uniform", "kelvin_helmholtz", "disc"}) {
    const io::Snapshot s = lattice_snapshot(4, 0.1, 0.0, setup);
    EXPECT_FALSE(is_centred_run(s)) << setup;
    EXPECT_FALSE(profile_centre(s)) << setup;
    EXPECT_THROW(radial_profile(s), InputError) << setup;
  }
  for (const char* setup : {"sedov", "toy_star", "evrard", "cloud"})
    EXPECT_TRUE(is_centred_run(lattice_snapshot(2, 0.0, 0.0, setup))) << setup;
}

}  // namespace
}  // namespace orbita::maps
