// `orbita render` on galaxy runs (dark matter and stars): frames, rotation curves, movie, VTU.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "galaxy_run.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/render/image.hpp"
#include "orbita/render/render_run.hpp"
#include "orbita/render/vtk_export.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;

// Standard deviation of the luminance: 0 for a blank picture.
double spread(const maps::RgbImage& img) {
  double s = 0, s2 = 0;
  const double n = double(img.width) * img.height;
  for (std::size_t q = 0; q + 2 < img.rgb.size(); q += 3) {
    const double l = (img.rgb[q] + img.rgb[q + 1] + img.rgb[q + 2]) / 3.0;
    s += l, s2 += l * l;
  }
  return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
}

void expect_picture(const fs::path& p, int width, int height) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const maps::RgbImage img = read_png(p);
  EXPECT_EQ(img.width, width) << p;
  EXPECT_EQ(img.height, height) << p;
  EXPECT_GT(spread(img), 5.0) << p << " looks blank";
}

TEST(RenderGalaxy, GalaxyRunWritesFramesRotationCurvesMovieAndVtu) {
  unsetenv("DISPLAY");
  const fs::path run = testing::make_galaxy_run("galaxy", {});
  RenderOptions o;
  o.resolution = 128;
  o.quiet = true;
  int provider_calls = 0;
  o.analytic_rotation = [&](const std::string& scene, const std::vector<double>& R) {
    ++provider_calls;
    EXPECT_NE(scene.find("galaxy"), std::string::npos);
    return std::vector<maps::AnalyticCurve>{{"halo", std::vector<double>(R.size(), 1.0)}};
  };
  const RenderSummary sum = render_run(run, o);
  EXPECT_EQ(provider_calls, 2);
  const fs::path out = run / "render";
  const int side = 96;  // colour-bar panel at resolution 128
  for (const char* label : {"0000", "0001"}) {
    const std::string l = label;
    for (const char* c : {"gas", "stars", "dark_matter"})
      expect_picture(out / ("galaxy_" + std::string(c) + "_" + l + ".png"), 2 * (128 + side), 128);
    expect_picture(out / ("galaxy_composite_" + l + ".png"), 256, 128);
    expect_picture(out / ("rotation_curve_" + l + ".png"), 800, 500);
    // Every particle type in ParaView files, with all of its fields.
    const io::Snapshot s = io::read_snapshot(io::snapshot_path(run, l == "0000" ? 0 : 1));
    const std::pair<const char*, const io::ParticleGroup*> parts[] = {
        {"dark_matter", &s.dark_matter}, {"stars", &s.stars}, {"gas", &s.gas}};
    for (const auto& [name, g] : parts) {
      const VtkContents v = read_vtk_xml(out / "vtk" / (std::string(name) + "_" + l + ".vtu"));
      EXPECT_EQ(v.points, g->count) << name;
      for (const io::Dataset& d : g->fields) {
        if (d.info.name == "Coordinates") continue;
        bool found = false;
        for (const VtkArray& a : v.point_arrays) found |= a.name == d.info.name;
        EXPECT_TRUE(found) << name << " lacks " << d.info.name;
      }
    }
  }
  EXPECT_EQ(sum.snapshots, 2u);
  std::ifstream pvd(out / "snapshots.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  EXPECT_NE(text.str().find("part=\"2\" file=\"vtk/dark_matter_0001.vtu\""), std::string::npos);
  EXPECT_NE(text.str().find("part=\"3\" file=\"vtk/stars_0001.vtu\""), std::string::npos);
  if (std::system("command -v ffmpeg > /dev/null 2>&1") == 0) {
    EXPECT_EQ(sum.galaxy_movie, out / "galaxy_movie.mp4");
    EXPECT_GT(fs::file_size(out / "galaxy_movie.mp4"), 1000u);
  } else {
    EXPECT_TRUE(sum.galaxy_movie.empty());
  }
}

// A run of dark matter alone: its frames and curve, no composite; the movie of its frames.
TEST(RenderGalaxy, DarkMatterOnlyRun) {
  unsetenv("DISPLAY");
  testing::GalaxySpec g;
  g.snapshots = 1, g.stars = 0, g.gas = 0;
  const fs::path run = testing::make_galaxy_run("galaxy_dm", g);
  RenderOptions o;
  o.resolution = 64;
  o.quiet = true;
  o.vtk = false;
  render_run(run, o);
  expect_picture(run / "render" / "galaxy_dark_matter_0000.png", 2 * (64 + 96), 64);
  EXPECT_FALSE(fs::exists(run / "render" / "galaxy_composite_0000.png"));
  EXPECT_FALSE(fs::exists(run / "render" / "galaxy_stars_0000.png"));
  expect_picture(run / "render" / "rotation_curve_0000.png", 800, 500);
}

// Not part of the suite: a larger galaxy for looking at (ORBITA_GALAXY_SAMPLE=1, 512 pixels).
TEST(RenderGalaxy, DISABLED_Sample) {
  unsetenv("DISPLAY");
  testing::GalaxySpec g;
  g.snapshots = 3, g.dark_matter = 200000, g.stars = 200000, g.gas = 100000;
  const fs::path run = testing::make_galaxy_run("galaxy_sample", g);
  RenderOptions o;
  o.quiet = false;
  render_run(run, o);
}

}  // namespace
}  // namespace orbita::render
