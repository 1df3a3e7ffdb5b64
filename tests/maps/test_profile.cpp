// Profile data of tube runs: the four panels from the snapshot's datasets, and the exact Riemann
// solution of Sod runs (from the resolved scene) along them, mirror interface included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "orbita/analysis/riemann.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/maps/profile.hpp"
#include "orbita/maps/shock_tube.hpp"

namespace orbita::maps {
namespace {

constexpr double kGamma = 5.0 / 3.0, kTime = 0.2;

io::Dataset dataset(const std::string& name, int components, std::vector<double> values) {
  io::Dataset d;
  d.info.name = name;
  d.components = components;
  d.values = std::move(values);
  return d;
}

// A 1D Sod snapshot at t = 0.2 (held in memory, as read back): 400 particles on |x| < 0.5 carrying
// the exact solution, with the resolved scene's parameters.
io::Snapshot sod_snapshot() {
  const analysis::ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, kGamma);
  const int n = 400;
  std::vector<double> x(3 * n, 0.0), v(3 * n, 0.0), rho(n), P(n), u(n);
  for (int i = 0; i < n; ++i) {
    x[3 * i] = -0.5 + (i + 0.5) / n;
    const analysis::Primitive e = ex.sample(x[3 * i] / kTime);
    v[3 * i] = e.u, rho[i] = e.rho, P[i] = e.P, u[i] = e.P / ((kGamma - 1) * e.rho);
  }
  io::Snapshot s;
  s.time = kTime;
  s.parameters = {{"setup.type", "\"sod\""},    {"eos.gamma", "1.6666666666666667"},
                  {"setup.rho_left", "1.0"},    {"setup.P_left", "1.0"},
                  {"setup.rho_right", "0.125"}, {"setup.P_right", "0.1"}};
  s.gas.count = std::size_t(n);
  s.gas.fields = {dataset("Coordinates", 3, x), dataset("Velocities", 3, v),
                  dataset("Density", 1, rho), dataset("Pressure", 1, P),
                  dataset("InternalEnergy", 1, u)};
  return s;
}

// Linear interpolation of a line (x increasing) at x.
double on_line(const std::vector<double>& lx, const std::vector<double>& ly, double x) {
  const auto it = std::upper_bound(lx.begin(), lx.end(), x);
  const std::size_t k = std::clamp<std::size_t>(std::size_t(it - lx.begin()), 1, lx.size() - 1);
  const double f = (x - lx[k - 1]) / (lx[k] - lx[k - 1]);
  return ly[k - 1] + f * (ly[k] - ly[k - 1]);
}

TEST(Profile, PanelsHoldTheParticlesAndTheExactLine) {
  const io::Snapshot s = sod_snapshot();
  ASSERT_TRUE(is_shock_tube(s));
  const auto panels = profile_panels(s);
  const char* titles[4] = {"Density", "Pressure", "Velocity", "Internal energy"};
  const io::Dataset* data[4] = {s.gas.find("Density"), s.gas.find("Pressure"),
                                s.gas.find("Velocities"), s.gas.find("InternalEnergy")};
  for (int q = 0; q < 4; ++q) {
    const ProfilePanel& p = panels[q];
    EXPECT_EQ(p.title, titles[q]);
    ASSERT_EQ(p.x.size(), 400u);
    ASSERT_EQ(p.ex_x.size(), 2001u);  // the line over the particles' x range
    EXPECT_DOUBLE_EQ(p.ex_x.front(), p.x.front());
    EXPECT_DOUBLE_EQ(p.ex_x.back(), p.x.back());
    // Particles on the exact solution: the line passes through them except within a line step
    // of the discontinuities (contact, shock) and the rarefaction's corners.
    std::size_t near = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      EXPECT_EQ(p.y[i], data[q]->values[i * data[q]->components]);  // x component of vectors
      near += std::abs(on_line(p.ex_x, p.ex_y, p.x[i]) - p.y[i]) <= 1e-3 * std::abs(p.y[i]) + 1e-9;
    }
    EXPECT_GT(near, 390u) << titles[q];
  }
}

TEST(Profile, OtherRunsHaveNoExactLineAndNeedGasWithDensity) {
  io::Snapshot s = sod_snapshot();
  s.parameters["setup.type"] = "\"uniform\"";
  EXPECT_FALSE(shock_tube_exact(s).has_value());
  const auto panels = profile_panels(s);
  EXPECT_TRUE(panels[0].ex_x.empty());
  EXPECT_EQ(panels[0].x.size(), 400u);
  // A missing dataset leaves its panel empty; Density and Coordinates are required.
  s.gas.fields.erase(s.gas.fields.begin() + 3);  // Pressure
  EXPECT_TRUE(profile_panels(s)[1].x.empty());
  s.gas.fields.erase(s.gas.fields.begin() + 2);  // Density
  EXPECT_THROW(profile_panels(s), InputError);
  EXPECT_THROW(profile_panels(io::Snapshot{}), InputError);
}

TEST(Profile, SodParametersComeFromTheScene) {
  io::Snapshot s = sod_snapshot();
  const auto ex = shock_tube_exact(s);
  ASSERT_TRUE(ex.has_value());
  EXPECT_DOUBLE_EQ(ex->gamma(), kGamma);
  EXPECT_DOUBLE_EQ(ex->sample(-1e300).rho, 1.0);
  EXPECT_DOUBLE_EQ(ex->sample(1e300).P, 0.1);
  s.parameters.erase("setup.P_left");
  try {
    shock_tube_exact(s);
    ADD_FAILURE() << "a missing parameter was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("setup.P_left"), std::string::npos) << e.what();
  }
}

// The periodic tube [-1, 1): the interface at 0 and its mirror at +-1, where the right state
// (on [0, 1)) meets the left one (on [-1, 0)) again: near x = +-1 the mirror's similarity
// solution, elsewhere the interface's.
TEST(Profile, TubeExactHasTheMirrorInterface) {
  const analysis::ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, kGamma);
  const analysis::ExactRiemann mirror({0.125, 0.0, 0.1}, {1.0, 0.0, 1.0}, kGamma);
  const double t = 0.01;
  EXPECT_DOUBLE_EQ(tube_exact(ex, mirror, -0.3, t).rho, 1.0);
  EXPECT_DOUBLE_EQ(tube_exact(ex, mirror, 0.3, t).rho, 0.125);
  EXPECT_EQ(tube_exact(ex, mirror, 0.995, t).rho, mirror.sample((0.995 - 1.0) / t).rho);
  EXPECT_EQ(tube_exact(ex, mirror, -0.995, t).rho, mirror.sample((-0.995 + 1.0) / t).rho);
  // Both inside the mirror's waves (shocked gas left of x = 1, the rarefaction right of -1).
  for (double x : {0.995, -0.995}) {
    EXPECT_GT(tube_exact(ex, mirror, x, t).rho, 0.13) << x;
    EXPECT_LT(tube_exact(ex, mirror, x, t).rho, 0.99) << x;
  }
  EXPECT_DOUBLE_EQ(tube_exact(ex, mirror, 0.995, 0.0).rho, 0.125);  // t = 0: the initial states
  EXPECT_DOUBLE_EQ(tube_exact(ex, mirror, -0.995, 0.0).rho, 1.0);
}

}  // namespace
}  // namespace orbita::maps
