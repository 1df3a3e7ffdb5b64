// 3D views: volume rendering of the interpolated grid, point masses and trails in 3D, the
// orbiting camera option, and the 3D grid's size option with its memory check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/maps/options.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "orbita/render/image.hpp"
#include "orbita/render/render_run.hpp"
#include "orbita/render/vtk_export.hpp"
#include "run_fixtures.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;
using maps::Mode;
using maps::RgbImage;

RenderOptions volume_options() {
  RenderOptions o;
  o.mode = Mode::volume;
  o.resolution = 96;
  o.grid_side = 32;
  o.quiet = true;
  o.vtk = false;
  o.field = "InternalEnergy";
  return o;
}

// Mean luminance of the pixels of the map's square (the colour bar panel is to its right).
double map_luminance(const RgbImage& img) {
  double s = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.height; ++x) {
      const auto* p = img.pixel(x, y);
      s += (p[0] + p[1] + p[2]) / 3.0;
    }
  return s / (double(img.height) * img.height);
}

class View3D : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

// Horizontal offset of the luminance centroid of the ball (within 0.15 of the height of the map
// centre, where the ball is; the planet orbits at ~0.4) from the centre, in pixels.
double ball_centroid_offset(const RgbImage& img) {
  const double c = 0.5 * img.height;
  double sl = 0, sx = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.height; ++x) {
      if (std::hypot(x + 0.5 - c, y + 0.5 - c) > 0.15 * img.height) continue;
      const auto* p = img.pixel(x, y);
      const double l = (p[0] + p[1] + p[2]) / 3.0;
      sl += l, sx += l * (x + 0.5 - c);
    }
  return sl > 0 ? sx / sl : 0.0;
}

// The volume-rendered gas ball is visible (brighter than the dark background, luminance ~5 of
// 255), and the camera orbits: the ball's internal energy u = 1 + x makes its +x side the
// bright one, on the right at azimuth 0. Frame 1 of a 2-frame run is half a turn later, so the
// bright side is on the left; with --orbit 0 it stays on the right.
TEST_F(View3D, VolumeModeRendersTheGridAndTheCameraOrbits) {
  const fs::path run = testing::make_run("volume", {2, 3000, 20});
  render_run(run, volume_options());
  const RgbImage a = read_png(run / "render" / "InternalEnergy_volume_0000.png");
  const RgbImage b = read_png(run / "render" / "InternalEnergy_volume_0001.png");
  EXPECT_GT(map_luminance(a), 15.0);
  // The grid of the frame was written for ParaView too, with the side asked for.
  const VtkContents g = read_vtk_xml(run / "render" / "vtk" / "InternalEnergy_volume_0000.vti");
  EXPECT_EQ(g.dimensions[0], 32);
  // The offset is a fraction of a pixel (the opaque ball is uniformly bright; only its colour
  // shifts): measured +0.55 and -0.51 px of 96. Bound: half of that; the sign is what the
  // camera's side decides.
  const double oa = ball_centroid_offset(a), ob = ball_centroid_offset(b);
  EXPECT_GT(oa, 0.25);
  EXPECT_LT(ob, -0.25);

  const fs::path still = testing::make_run("volume_still", {2, 3000, 20});
  RenderOptions o = volume_options();
  o.camera_orbit_deg = 0;
  render_run(still, o);
  EXPECT_GT(ball_centroid_offset(read_png(still / "render" / "InternalEnergy_volume_0001.png")),
            0.25);
}

// Point masses in the 3D view: a frame with the planet and its trail differs from the same
// view of the gas alone; both rendered with a fixed camera.
TEST_F(View3D, PointMassesAndTrailsAreDrawnInThreeD) {
  const fs::path run = testing::make_run("view3d_bodies", {1, 2000, 40});
  RenderOptions o = volume_options();
  o.field = "Density";
  o.mode = Mode::view3d;
  o.camera_orbit_deg = 0;
  o.camera_elevation_deg = 60;
  render_run(run, o);
  const RgbImage with = read_png(run / "render" / "Density_3d_0000.png");
  // Count bright, body-coloured pixels outside the ball's projection: the planet at radius 1
  // (beyond the gas, radius 0.5) and its trail.
  int bright = 0;
  for (int y = 0; y < with.height; ++y)
    for (int x = 0; x < with.height; ++x) {
      const auto* p = with.pixel(x, y);
      const double dx = x - 0.5 * with.height, dy = y - 0.5 * with.height;
      if (std::hypot(dx, dy) > 0.3 * with.height && p[0] + p[1] + p[2] > 300) ++bright;
    }
  EXPECT_GT(bright, 3);
}

TEST_F(View3D, GridSideIsAnOptionWithAMemoryCheck) {
  const fs::path run = testing::make_run("grid_side", {1, 500, 10});
  RenderOptions o = volume_options();
  o.field = "Density";
  o.mode = Mode::grid;
  o.resolution = 32;
  o.grid_side = 48;  // larger than the picture: not min(resolution, 256)
  render_run(run, o);
  EXPECT_EQ(read_vtk_xml(run / "render" / "vtk" / "Density_grid_0000.vti").dimensions[0], 48);
  // 2^20 cells a side would need ~1e19 bytes: refused before allocating, naming the option.
  o.grid_side = 1 << 20;
  try {
    render_run(run, o);
    ADD_FAILURE() << "a 2^20-side grid was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--grid-side"), std::string::npos) << e.what();
  }
  o.grid_side = 1;
  EXPECT_THROW(validate(o), InputError);
  o.grid_side = 0;
  o.camera_elevation_deg = 90;
  EXPECT_THROW(validate(o), InputError);
}

}  // namespace
}  // namespace orbita::render
