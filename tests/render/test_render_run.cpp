// render_run end to end on synthetic runs, with DISPLAY unset (no X server may be needed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "orbita/core/errors.hpp"
#include "orbita/io/snapshot.hpp"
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

// Standard deviation of the luminance: 0 for a blank picture.
double luminance_spread(const RgbImage& img) {
  double s = 0, s2 = 0;
  const double n = double(img.width) * img.height;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.pixel(x, y);
      const double l = (p[0] + p[1] + p[2]) / 3.0;
      s += l, s2 += l * l;
    }
  return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
}

RenderOptions quiet_options() {
  RenderOptions o;
  o.resolution = 128;
  o.quiet = true;
  return o;
}

const VtkArray* find(const std::vector<VtkArray>& v, const std::string& name) {
  for (const auto& a : v)
    if (a.name == name) return &a;
  return nullptr;
}

// Every dataset of a snapshot group appears in the .vtu with the same values and layout.
void expect_group_in_vtu(const io::ParticleGroup& g, const fs::path& vtu) {
  const VtkContents c = read_vtk_xml(vtu);
  EXPECT_EQ(c.type, "UnstructuredGrid");
  ASSERT_EQ(c.points, g.count);
  EXPECT_EQ(c.cells, g.count);
  for (const io::Dataset& d : g.fields) {
    if (d.info.name == "Coordinates") {
      for (std::size_t k = 0; k < d.values.size(); ++k) ASSERT_EQ(c.coordinates[k], d.values[k]);
      continue;
    }
    const VtkArray* a = find(c.point_arrays, d.info.name);
    ASSERT_NE(a, nullptr) << d.info.name << " missing from " << vtu;
    EXPECT_EQ(a->components, d.components) << d.info.name;
    ASSERT_EQ(a->values.size(), d.values.size()) << d.info.name;
    for (std::size_t k = 0; k < d.values.size(); ++k) ASSERT_EQ(a->values[k], d.values[k]);
  }
  const VtkArray* ids = find(c.point_arrays, "ParticleIDs");
  ASSERT_NE(ids, nullptr);
  for (std::size_t i = 0; i < g.count; ++i) EXPECT_EQ(ids->values[i], double(g.ids[i]));
}

class RenderRun : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

TEST_F(RenderRun, NBodyRunWritesFramesVtkAndPlots) {
  const fs::path run = testing::make_run("nbody", {});
  const RenderSummary sum = render_run(run, quiet_options());
  EXPECT_EQ(sum.snapshots, 3u);
  for (const char* name : {"orbits_0000.png", "orbits_0001.png", "orbits_0002.png",
                           "energy_error.png", "angular_momentum_error.png", "eccentricity.png"}) {
    const RgbImage img = read_png(run / "render" / name);
    EXPECT_GT(luminance_spread(img), 5.0) << name << " looks blank";
  }
  // Point masses with every field, the collection with the snapshot times, the orbits.
  for (int k = 0; k < 3; ++k) {
    const io::Snapshot s = io::read_snapshot(io::snapshot_path(run, k));
    expect_group_in_vtu(s.points,
                        run / "render" / "vtk" / ("points_000" + std::to_string(k) + ".vtu"));
  }
  std::ifstream pvd(run / "render" / "snapshots.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  const std::regex entry(R"re(<DataSet timestep="([^"]+)" group="" part="1" file="([^"]+)"/>)re");
  std::vector<double> times;
  const std::string xml = text.str();
  for (std::sregex_iterator it(xml.begin(), xml.end(), entry), end; it != end; ++it) {
    times.push_back(std::stod((*it)[1]));
    EXPECT_TRUE(fs::exists(run / "render" / (*it)[2].str())) << (*it)[2];
  }
  ASSERT_EQ(times.size(), 3u);
  EXPECT_DOUBLE_EQ(times[1], M_PI);
  const VtkContents orbits = read_vtk_xml(run / "render" / "orbits.vtp");
  EXPECT_EQ(orbits.cells, 2u);
  EXPECT_EQ(orbits.points, 120u);
  EXPECT_EQ(orbits.field_strings, (std::vector<std::string>{"star", "planet"}));
  ASSERT_NE(find(orbits.point_arrays, "Time"), nullptr);
}

TEST_F(RenderRun, GasRunColumnDensityFramesAndVtu) {
  const fs::path run = testing::make_run("gas", {2, 3000, 30});
  RenderOptions o = quiet_options();
  o.log = true;
  const RenderSummary sum = render_run(run, o);
  for (const char* name : {"Density_column_0000.png", "Density_column_0001.png"}) {
    const RgbImage img = read_png(run / "render" / name);
    EXPECT_EQ(img.width, 128 + 96);  // map + colour-bar panel
    EXPECT_EQ(img.height, 128);
    EXPECT_GT(luminance_spread(img), 10.0) << name;
  }
  const io::Snapshot s = io::read_snapshot(io::snapshot_path(run, 0));
  expect_group_in_vtu(s.gas, run / "render" / "vtk" / "gas_0000.vtu");
}

TEST_F(RenderRun, GridModeWritesVtiWithTheInterpolatedField) {
  const fs::path run = testing::make_run("grid", {1, 2000, 10});
  RenderOptions o = quiet_options();
  o.mode = Mode::grid;
  o.resolution = 32;
  o.vtk = false;
  render_run(run, o);
  const VtkContents g = read_vtk_xml(run / "render" / "vtk" / "Density_grid_0000.vti");
  EXPECT_EQ(g.type, "ImageData");
  EXPECT_EQ(g.dimensions[0], 32);
  const VtkArray* rho = find(g.point_arrays, "Density");
  ASSERT_NE(rho, nullptr);
  // The ball's density (1e-3 / (4/3 pi 0.5^3) = 1.9e-3) at its centre, to the 10 % that 2000
  // random particles allow (SPH density noise ~ 1/sqrt(neighbours ~ 60)).
  const double centre = rho->values[(std::size_t(g.dimensions[2]) / 2 * 32 + 16) * 32 + 16];
  EXPECT_NEAR(centre, 1.9099e-3, 0.1 * 1.9099e-3);
}

TEST_F(RenderRun, ThreeDViewOrbitsTheGas) {
  const fs::path run = testing::make_run("view3d", {2, 2000, 10});
  RenderOptions o = quiet_options();
  o.mode = Mode::view3d;
  o.field = "InternalEnergy";  // u = 1 + x: a gradient across the ball
  o.vtk = false;
  render_run(run, o);
  const RgbImage a = read_png(run / "render" / "InternalEnergy_3d_0000.png");
  const RgbImage b = read_png(run / "render" / "InternalEnergy_3d_0001.png");
  EXPECT_GT(luminance_spread(a), 10.0);
  // The camera moved half a turn between the two frames: the pictures differ.
  EXPECT_GT(rms_difference(a, b), 5.0);
}

TEST_F(RenderRun, MovieWithFfmpegOrANoteWithout) {
  const fs::path run = testing::make_run("movie", {3, 0, 20});
  RenderOptions o = quiet_options();
  o.movie = true;
  o.vtk = false;
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  setenv("PATH", "/nonexistent", 1);
  RenderSummary sum = render_run(run, o);
  setenv("PATH", saved.c_str(), 1);
  EXPECT_TRUE(sum.movie.empty());
  ASSERT_EQ(sum.notes.size(), 1u);
  EXPECT_NE(sum.notes[0].find("ffmpeg not found"), std::string::npos);
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg here";
  sum = render_run(run, o);
  ASSERT_FALSE(sum.movie.empty()) << (sum.notes.empty() ? "" : sum.notes[0]);
  EXPECT_GT(fs::file_size(sum.movie), 1000u);
}

TEST_F(RenderRun, BadInputsAreInputErrors) {
  EXPECT_THROW(render_run("/nonexistent/run", quiet_options()), InputError);
  const fs::path empty = fs::path(ORBITA_BINARY_DIR) / "render_test_out" / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(render_run(empty, quiet_options()), InputError);
  const fs::path run = testing::make_run("badfield", {1, 500, 5});
  RenderOptions o = quiet_options();
  o.field = "Temperature";
  try {
    render_run(run, o);
    FAIL() << "unknown field accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("available: "), std::string::npos) << e.what();
  }
  o.field = "Velocities";  // a vector needs a component
  EXPECT_THROW(render_run(run, o), InputError);
  o.field = "Velocities.norm";
  EXPECT_NO_THROW(render_run(run, o));
}

// The colour range and the picture options; the map's choices are tested in tests/maps.
TEST(Options, RangeAndPictureOptionsAreChecked) {
  EXPECT_EQ(parse_range("-1e-3:2.5"), std::make_pair(-1e-3, 2.5));
  EXPECT_THROW(parse_range("3:1"), InputError);
  EXPECT_THROW(parse_range("1:"), InputError);
  EXPECT_THROW(parse_range("a:b"), InputError);
  RenderOptions o;
  o.log = true;
  o.range = {{-1.0, 1.0}};
  EXPECT_THROW(validate(o), InputError);
  o.range.reset();
  o.resolution = 4;  // a map option: RenderOptions extends maps::MapOptions
  EXPECT_THROW(validate(o), InputError);
}

// End to end: a run of the periodic box [-0.5, 0.5)^3 (its snapshots' /Header domain); grid
// mode's .vti must be the box itself and uniform to its faces (the same 2e-3 summation error;
// the grid's cell centres are points like the slice's pixels).
TEST(Periodic, RenderRunUsesTheBoxOfAPeriodicScene) {
  const auto run = testing::make_run("periodic", {1, 0, 0, 16});
  RenderOptions o;
  o.quiet = true;
  o.mode = maps::Mode::grid;
  o.resolution = 32;
  o.vtk = false;
  render_run(run, o);
  const VtkContents g = read_vtk_xml(run / "render" / "vtk" / "Density_grid_0000.vti");
  ASSERT_EQ(g.dimensions[0], 32);
  ASSERT_EQ(g.dimensions[2], 32);  // the box depth, cubic cells
  const VtkArray* rho = nullptr;
  for (const auto& a : g.point_arrays)
    if (a.name == "Density") rho = &a;
  ASSERT_NE(rho, nullptr);
  double worst = 0;
  for (double x : rho->values) worst = std::max(worst, std::abs(x - 1.0));
  EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace orbita::render
