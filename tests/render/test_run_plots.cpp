// The plots of every run besides its maps: energy_components.png from the time series and
// radial_profile_NNNN.png of centred runs, drawn with DISPLAY unset on synthetic run directories.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/radial_profile.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "orbita/render/image.hpp"
#include "orbita/render/render_run.hpp"
#include "run_fixtures.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;
using maps::RgbImage;

// Pixels within `tol` of the colour in every channel, in the rectangle [x0, x1) x [y0, y1).
std::size_t count_colour(const RgbImage& img, int r, int g, int b, int tol = 40, int x0 = 0,
                         int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = img.width;
  if (y1 < 0) y1 = img.height;
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const auto* p = img.pixel(x, y);
      n += std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
    }
  return n;
}

bool listed(const RenderSummary& sum, const fs::path& p) {
  for (const auto& q : sum.pictures)
    if (q == p) return true;
  return false;
}

RenderOptions quiet(int resolution = 64) {
  RenderOptions o;
  o.resolution = resolution;
  o.vtk = false;
  o.map_data = false;
  o.quiet = true;
  return o;
}

// The colours of energy_components.png (Okabe-Ito): kinetic, thermal, potential; total black.
struct Colour {
  const char* name;
  int r, g, b;
};
constexpr Colour kComponents[3] = {{"kinetic (blue)", 0, 114, 178},
                                   {"thermal (orange)", 230, 159, 0},
                                   {"potential (green)", 0, 158, 115}};

TEST(RunPlots, EnergyComponentsOfAGasRun) {
  // Kinetic, thermal and potential energy all vary: four lines, each a few hundred pixels of its
  // colour in the 800 x 500 chart (line width 2 over ~700 px; measured 700-2300), the total in
  // black inside the plot area (away from the axis labels and the legend); the relative error
  // chart is still written.
  unsetenv("DISPLAY");
  testing::RunSpec spec;
  spec.snapshots = 1;
  spec.lattice = 8;
  spec.energies = true;
  const fs::path run = testing::make_run("plots_energies", spec);
  const RenderSummary sum = render_run(run, quiet());
  const fs::path p = run / "render" / "energy_components.png";
  ASSERT_TRUE(fs::exists(p));
  EXPECT_TRUE(listed(sum, p));
  EXPECT_TRUE(fs::exists(run / "render" / "energy_error.png"));
  const RgbImage img = read_png(p);
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 500);
  for (const Colour& c : kComponents) {
    const std::size_t n = count_colour(img, c.r, c.g, c.b);
    std::printf("energy_components: %zu %s pixels\n", n, c.name);
    EXPECT_GT(n, 300u) << c.name;
  }
  const std::size_t black = count_colour(img, 0, 0, 0, 30, 120, 40, 680, 440);
  std::printf("energy_components: %zu black pixels in the plot area\n", black);
  EXPECT_GT(black, 300u) << "total";
}

TEST(RunPlots, EnergyComponentsOnlyWhereNonZero) {
  // The N-body fixture's rows have only a kinetic energy, nearly constant (-5e-4, varying by
  // 2e-8): the chart holds it and the total (blue over black: the same values), no thermal or
  // potential line (no orange or green beyond a few anti-aliased pixels). VTK draws no line that
  // varies by so little against its size: the chart shows E - offset (axis title), and the line
  // is there.
  unsetenv("DISPLAY");
  const fs::path run = testing::make_run("plots_kinetic_only", {});
  render_run(run, quiet());
  const RgbImage img = read_png(run / "render" / "energy_components.png");
  EXPECT_GT(count_colour(img, 0, 114, 178), 300u);
  EXPECT_LT(count_colour(img, 230, 159, 0, 25), 20u);
  EXPECT_LT(count_colour(img, 0, 158, 115, 25), 20u);
}

TEST(RunPlots, CentredRunGetsRadialProfiles) {
  // A sedov run on the uniform lattice (16^3 particles at rho = 1 in [-0.5, 0.5)^3, the setup's
  // parameters, velocities and pressures scattered about v = 0.2 r and P = 2/3) at t = 0, 0.1,
  // 0.2: radial_profile_NNNN.png for every snapshot, four panels of 640 x 400, not blank, with
  // the particles (blue), the binned mean (black) in every panel and
  // the Sedov-Taylor line (vermillion) from t > 0 on. The mean density that is drawn is the
  // lattice density 1 to rounding (1e-12).
  unsetenv("DISPLAY");
  testing::RunSpec spec;
  spec.lattice = 16;
  spec.setup = "sedov";
  const fs::path run = testing::make_run("plots_radial", spec);
  const RenderSummary sum = render_run(run, quiet());
  for (int k = 0; k < 3; ++k) {
    const fs::path p = run / "render" / ("radial_profile_000" + std::to_string(k) + ".png");
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_TRUE(listed(sum, p));
    const RgbImage img = read_png(p);
    ASSERT_EQ(img.width, 1280);
    ASSERT_EQ(img.height, 800);
    for (int q = 0; q < 4; ++q) {
      const int x0 = (q % 2) * 640, y0 = (q / 2) * 400;
      const std::size_t dots = count_colour(img, 0, 114, 178, 40, x0, y0, x0 + 640, y0 + 400);
      const std::size_t mean = count_colour(img, 0, 0, 0, 30, x0 + 60, y0 + 60, x0 + 620, y0 + 340);
      const std::size_t exact =
          count_colour(img, 213, 94, 0, 40, x0 + 60, y0 + 60, x0 + 620, y0 + 340);
      std::printf("radial_profile_%04d panel %d: %zu dot, %zu mean, %zu exact pixels\n", k, q, dots,
                  mean, exact);
      // The density (1 everywhere) hides its particles under the mean; the others scatter.
      if (q > 0) {
        EXPECT_GT(dots, 200u) << "panel " << q << " of snapshot " << k;
      }
      EXPECT_GT(mean, 200u) << "panel " << q << " of snapshot " << k;
      if (k == 0)
        EXPECT_EQ(exact, 0u) << "no analytic line at t = 0";
      else
        EXPECT_GT(exact, 200u) << "panel " << q << " of snapshot " << k;
    }
    const io::Snapshot s = io::read_snapshot(io::snapshot_path(run, std::size_t(k)));
    const auto panels = maps::radial_profile(s);
    ASSERT_GE(panels[0].mean_y.size(), 10u);
    for (double rho : panels[0].mean_y) EXPECT_NEAR(rho, 1.0, 1e-12);
  }
  // A run that is not centred gets none.
  testing::RunSpec uniform;
  uniform.snapshots = 1;
  uniform.lattice = 8;
  const fs::path other = testing::make_run("plots_not_centred", uniform);
  render_run(other, quiet());
  EXPECT_FALSE(fs::exists(other / "render" / "radial_profile_0000.png"));
}

}  // namespace
}  // namespace orbita::render
