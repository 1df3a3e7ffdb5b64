// Off-screen frames: rendered with DISPLAY unset (no X server), they must contain the scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "orbita/maps/rgb_image.hpp"
#include "orbita/render/frames.hpp"
#include "orbita/render/image.hpp"

namespace orbita::render {
namespace {

using maps::RgbImage;

struct TwoBodies {
  std::vector<double> x{0.0, 1.0}, y{0.0, 0.0}, z{0.0, 0.0}, m{1.0, 1e-3};
  ParticleGroupView view() const {
    ParticleGroupView v;
    v.kind = "point_masses";
    v.count = 2;
    v.fields.push_back(vector_field({"Coordinates", dim::length, "positions"}, x, y, z));
    v.fields.push_back(scalar_field({"Masses", dim::mass, "masses"}, m));
    return v;
  }
};

// A circular orbit of radius 1 sampled at 200 rows.
io::Timeseries circle() {
  io::Timeseries ts;
  ts.body_names = {"star", "planet"};
  for (int r = 0; r < 200; ++r) {
    const double t = 2 * M_PI * r / 199.0;
    ts.orbit_time.push_back(t);
    ts.position.push_back({Vec3::Zero(), Vec3(std::cos(t), std::sin(t), 0)});
  }
  return ts;
}

double luminance(const RgbImage& img, int x, int y) {
  const auto* p = img.pixel(x, y);
  return (p[0] + p[1] + p[2]) / 3.0;
}

TEST(Frames, OrbitPictureIsNotBlankWithoutDisplay) {
  unsetenv("DISPLAY");
  FrameRenderer fr(200, 200);
  TwoBodies b;
  FrameInfo info;
  info.time = 2 * M_PI;
  info.units = UnitSystem::solar();
  info.x0 = -1.5, info.x1 = 1.5, info.y0 = -1.5, info.y1 = 1.5;
  const RgbImage img = fr.orbits(b.view(), circle(), info);
  // Kept for people to look at: build-dir/render_test_out/orbits.png.
  std::filesystem::create_directories(ORBITA_BINARY_DIR "/render_test_out");
  write_png(ORBITA_BINARY_DIR "/render_test_out/orbits.png", img);
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 200);
  // Mean and spread of the luminance: a blank (uniform) picture has zero spread.
  double s = 0, s2 = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const double l = luminance(img, x, y);
      s += l, s2 += l * l;
    }
  const double n = 200.0 * 200.0, mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_LT(mean, 60.0) << "dark background expected";
  EXPECT_GT(sd, 5.0) << "picture looks blank";
  // The trail passes through (0, 1) in world units: pixel column 100, row 200 * (1.5-1)/3 = 33.
  // Allow the line width and rasterisation: brightest pixel within 3 px of there.
  double best = 0;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) best = std::max(best, luminance(img, 100 + dx, 33 + dy));
  EXPECT_GT(best, 80.0) << "no trail where the orbit passes";
  // The star (body 0) sits at the centre.
  EXPECT_GT(luminance(img, 100, 100), 150.0);
  // Empty sky between the orbit and the star.
  EXPECT_LT(luminance(img, 100 + 25, 100 + 25), 40.0);
}

}  // namespace
}  // namespace orbita::render
