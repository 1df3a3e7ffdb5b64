// Image regression: deterministic scenes rendered off-screen and compared with the PNGs in
// tests/render/baselines by RMS difference. To refresh the baselines after an intended change of
// the pictures, run the suite with ORBITA_UPDATE_BASELINES=1 (it then writes instead of comparing)
// and commit the new PNGs after looking at them (docs/render.md, "Image baselines").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "orbita/maps/colour_map.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "orbita/render/frames.hpp"
#include "orbita/render/image.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;
using maps::ColourMap;
using maps::ColourScale;
using maps::Map2D;
using maps::RgbImage;

// Software rasterisation (Mesa llvmpipe) and FreeType text are deterministic for one build, but
// anti-aliasing and font hinting may shift edge pixels between Mesa/VTK versions: 3 grey levels
// RMS allows that while any change of content (see the negative control) is > 10.
constexpr double kMaxRms = 3.0;

const fs::path kBaselines = fs::path(ORBITA_SOURCE_DIR) / "tests" / "render" / "baselines";

// A column-density-like map: two Gaussians in [-1, 1]^2.
Map2D blobs(int n) {
  Map2D m{n, n, -1.5, 1.5, -1.5, 1.5, {}};
  m.v.resize(std::size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = m.x0 + (i + 0.5) * m.dx(), y = m.y0 + (j + 0.5) * m.dy();
      m.at(i, j) = 10 * std::exp(-(x * x + y * y) / 0.1) +
                   std::exp(-((x - 0.8) * (x - 0.8) + y * y) / 0.02) + 1e-3;
    }
  return m;
}

struct Scene {
  std::vector<double> x{0.0, 0.8}, y{0.0, 0.0}, z{0.0, 0.0};
  io::Timeseries ts;
  Scene() {
    ts.body_names = {"star", "planet"};
    for (int r = 0; r <= 50; ++r) {
      const double t = 0.5 * M_PI * r / 50;
      ts.orbit_time.push_back(t);
      ts.position.push_back({Vec3::Zero(), Vec3(0.8 * std::cos(t), 0.8 * std::sin(t), 0)});
    }
  }
  ParticleGroupView points() const {
    ParticleGroupView v;
    v.kind = "point_masses";
    v.count = 2;
    v.fields.push_back(vector_field({"Coordinates", dim::length, ""}, x, y, z));
    return v;
  }
};

FrameInfo info() {
  FrameInfo f;
  f.time = M_PI;
  f.units = UnitSystem::solar();
  f.x0 = f.y0 = -1.5, f.x1 = f.y1 = 1.5;
  return f;
}

RgbImage render_map(ColourMap cmap, bool log) {
  Scene sc;
  const Map2D m = blobs(160);
  const ParticleGroupView pv = sc.points();
  FrameRenderer fr(256, 160);  // map 160 x 160 + colour-bar panel
  return fr.map(m, log ? ColourScale{1e-3, 10, true} : ColourScale{0, 10, false}, cmap,
                "Column density [Msun AU^-2]", &pv, sc.ts, info());
}

RgbImage render_orbits() {
  Scene sc;
  FrameRenderer fr(120, 120);
  return fr.orbits(sc.points(), sc.ts, info());
}

// Compares with (or, when refreshing, writes) baselines/NAME.png.
void check(const RgbImage& img, const std::string& name) {
  const fs::path p = kBaselines / (name + ".png");
  if (std::getenv("ORBITA_UPDATE_BASELINES")) {
    write_png(p, img);
    GTEST_SKIP() << "baseline written: " << p;
  }
  ASSERT_TRUE(fs::exists(p)) << p << " missing: run with ORBITA_UPDATE_BASELINES=1";
  const double rms = rms_difference(img, read_png(p));
  EXPECT_LT(rms, kMaxRms) << name;
  if (rms >= kMaxRms) write_png(fs::path(ORBITA_BINARY_DIR) / (name + "_actual.png"), img);
}

TEST(Regression, GasMapLogViridis) {
  unsetenv("DISPLAY");
  check(render_map(ColourMap::viridis, true), "map_log_viridis");
}
TEST(Regression, GasMapLinearDiverging) {
  unsetenv("DISPLAY");
  check(render_map(ColourMap::diverging, false), "map_linear_diverging");
}
TEST(Regression, Orbits) {
  unsetenv("DISPLAY");
  check(render_orbits(), "orbits");
}

// Negative control: a different picture (other colour map) must exceed the threshold by far.
TEST(Regression, NegativeControlDiffersFromTheBaseline) {
  unsetenv("DISPLAY");
  const fs::path p = kBaselines / "map_log_viridis.png";
  if (!fs::exists(p)) GTEST_SKIP() << "no baseline yet";
  EXPECT_GT(rms_difference(render_map(ColourMap::magma, true), read_png(p)), 4 * kMaxRms);
  EXPECT_GT(rms_difference(render_map(ColourMap::viridis, false), read_png(p)), 4 * kMaxRms);
}

}  // namespace
}  // namespace orbita::render
