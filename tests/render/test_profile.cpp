// Profile pictures of a shock-tube run (render --mode profile, and automatically for Sod runs),
// drawn with DISPLAY unset, on synthetic snapshots whose particles sit on the exact solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "orbita/analysis/riemann.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/render/image.hpp"
#include "orbita/render/render_run.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;
constexpr double kGamma = 5.0 / 3.0, kTime = 0.2;

// A 1D Sod run directory with one snapshot at t = 0.2: 400 particles on |x| < 0.5 carrying the
// exact solution, their density multiplied by `rho_factor` (1: exact).
fs::path make_sod_run(const std::string& name, double rho_factor) {
  const fs::path dir = fs::path(ORBITA_BINARY_DIR) / "render_test_out" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const analysis::ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, kGamma);
  GasParticles gas;
  const int n = 400;
  gas.resize(n);
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 + (i + 0.5) / n;
    const analysis::Primitive e = ex.sample(x / kTime);
    gas.id[i] = std::uint64_t(i);
    gas.x[i] = x, gas.y[i] = 0, gas.z[i] = 0;
    gas.vx[i] = e.u, gas.vy[i] = 0, gas.vz[i] = 0;
    gas.m[i] = 1e-3;
    gas.h[i] = 0.005;
    gas.rho[i] = rho_factor * e.rho;
    gas.P[i] = e.P;
    gas.u[i] = e.P / ((kGamma - 1) * e.rho);
  }
  io::SnapshotContent s;
  s.time = kTime;
  s.index = 0;
  s.parameters = {{"setup.type", "\"sod\""},    {"eos.gamma", "1.6666666666666667"},
                  {"setup.rho_left", "1.0"},    {"setup.P_left", "1.0"},
                  {"setup.rho_right", "0.125"}, {"setup.P_right", "0.1"},
                  {"sph.kernel", "\"cubic\""}};
  s.gas = gas.view();
  io::write_snapshot(io::snapshot_path(dir, 0), s);
  return dir;
}

bool is_dot(const std::uint8_t* p) {
  return p[2] > p[0] + 60 && p[2] > p[1] + 30;
}  // blue
bool is_line(const std::uint8_t* p) {
  return p[0] > p[1] + 70 && p[0] > p[2] + 120;
}  // vermillion

struct Coverage {
  double ink = 0;        // fraction of non-white pixels
  std::size_t dots = 0;  // particle-coloured pixels in the density panel
  double near_line = 0;  // of those, the fraction within 4 px of an exact-line pixel
};

// Density panel = top-left quarter of the picture.
Coverage coverage(const RgbImage& img) {
  Coverage c;
  std::size_t ink = 0, near = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.pixel(x, y);
      if (p[0] < 240 || p[1] < 240 || p[2] < 240) ++ink;
    }
  // The top 15% of the panel holds the title and the legend (in the axis headroom above the data).
  const int w = img.width / 2, h = img.height / 2;
  for (int y = int(0.15 * h); y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!is_dot(img.pixel(x, y))) continue;
      ++c.dots;
      bool found = false;
      for (int dy = -4; dy <= 4 && !found; ++dy)
        for (int dx = -4; dx <= 4 && !found; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < w && yy < h && is_line(img.pixel(xx, yy))) found = true;
        }
      near += found;
    }
  c.ink = double(ink) / (double(img.width) * img.height);
  c.near_line = c.dots ? double(near) / double(c.dots) : 0.0;
  return c;
}

RgbImage render_profile(const fs::path& dir, Mode mode) {
  RenderOptions o;
  o.mode = mode;
  o.vtk = false;
  o.quiet = true;
  o.resolution = 64;  // the map (column mode) is not what is tested here
  const RenderSummary r = render_run(dir, o);
  const fs::path p = dir / "render" / "profile_0000.png";
  EXPECT_TRUE(fs::exists(p));
  bool listed = false;
  for (const auto& q : r.pictures) listed = listed || q == p;
  EXPECT_TRUE(listed);
  return read_png(p);
}

TEST(Profile, ParsesTheMode) {
  EXPECT_EQ(parse_mode("profile"), Mode::profile);
}

TEST(Profile, SodRunDrawsParticlesOnTheExactSolution) {
  unsetenv("DISPLAY");
  const RgbImage img = render_profile(make_sod_run("profile_exact", 1.0), Mode::profile);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 800);
  const Coverage c = coverage(img);
  std::printf("profile: ink %.3f, %zu dot pixels, %.3f near the exact line\n", c.ink, c.dots,
              c.near_line);
  // Not blank: four framed charts with axes, ~400 dots and a line each (measured ink ~5-10%).
  EXPECT_GT(c.ink, 0.02);
  EXPECT_GT(c.dots, 200u);
  // The analytic line and the particles are drawn in the same axes: with the particles on the
  // exact solution almost every visible dot pixel touches the line (4 px ~ two marker radii
  // plus the line's half width); the legend swatch is outside the counted region.
  EXPECT_GT(c.near_line, 0.9);
}

TEST(Profile, DetectsDensityOffTheExactSolution) {
  // Same run with the particle density 40% high: the dots leave the line, so the check above
  // is sensitive to where the exact solution is drawn.
  unsetenv("DISPLAY");
  const Coverage c = coverage(render_profile(make_sod_run("profile_off", 1.4), Mode::profile));
  std::printf("profile (rho x 1.4): %.3f of the dot pixels near the exact line\n", c.near_line);
  EXPECT_LT(c.near_line, 0.6);
}

TEST(Profile, SodRunsGetProfilesInMapModesToo) {
  unsetenv("DISPLAY");
  const fs::path dir = make_sod_run("profile_column", 1.0);
  EXPECT_GT(coverage(render_profile(dir, Mode::column)).ink, 0.02);
  EXPECT_TRUE(fs::exists(dir / "render" / "Density_column_0000.png"));
}

}  // namespace
}  // namespace orbita::render
