// The numbers behind the map pictures: maps/map_NNNN_FIELD_MODE.h5 (read back with io::read_map)
// and .vti (read back with VTK's vtkXMLImageDataReader), and maps.pvd.
#include <gtest/gtest.h>

#include <fstream>
#include <numeric>
#include <sstream>

#include "orbita/io/map_file.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/render/render_run.hpp"
#include "orbita/render/vtk_export.hpp"
#include "run_fixtures.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;

RenderOptions small_options() {
  RenderOptions o;
  o.resolution = 48;
  o.quiet = true;
  return o;
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool has_string(const VtkContents& c, const std::string& s) {
  for (const auto& f : c.field_strings)
    if (f == s) return true;
  return false;
}

// The gas ball (radius 0.5, mass 1e-3) inside the planet's orbit (radius 1): the view holds the
// orbit, so every particle's kernel (support < 0.7) lies inside the map.
TEST(MapData, ColumnDensityFileIntegratesToTheGasMass) {
  const fs::path run = testing::make_run("map_column", {2, 1500, 20});
  RenderOptions o = small_options();
  o.field = "rho";  // an alias: the files are named by the dataset
  render_run(run, o);
  const io::Snapshot s = io::read_snapshot(io::snapshot_path(run, 1));
  const io::MapFile m = io::read_map(run / "render" / "maps" / "map_0001_density_column.h5");
  EXPECT_EQ(m.field, "Density");
  EXPECT_EQ(m.kind, "column");
  EXPECT_EQ(m.projection_axis, "z");
  EXPECT_EQ(m.weight, "mass");
  EXPECT_EQ(m.plane_axes[0], "x");
  EXPECT_EQ(m.plane_axes[1], "y");
  EXPECT_EQ(m.snapshot, "snapshot_0001.h5");
  EXPECT_EQ(m.time, s.time);
  EXPECT_EQ(m.units.name, s.units.name);
  EXPECT_EQ(m.dim.length, -2);
  EXPECT_EQ(m.dim.mass, 1);
  ASSERT_EQ(m.nx, 48);
  ASSERT_EQ(m.ny, 48);
  ASSERT_EQ(m.values.size(), 48u * 48u);
  // Pixel centres half a pixel inside the extent, which holds the orbit.
  const double dx = (m.extent[1] - m.extent[0]) / m.nx, dy = (m.extent[3] - m.extent[2]) / m.ny;
  EXPECT_NEAR(m.x().front(), m.extent[0] + 0.5 * dx, 1e-12);
  EXPECT_NEAR(m.y().back(), m.extent[3] - 0.5 * dy, 1e-12);
  EXPECT_LT(m.extent[0], -1.0);
  EXPECT_GT(m.extent[3], 1.0);
  // Column maps hold exact pixel averages of the projected kernel (column.hpp): the map's
  // integral is the gas mass to rounding; 1e-9 relative leaves room for the sums of 2304 pixels
  // and 1500 particles.
  const double mass = std::accumulate(m.values.begin(), m.values.end(), 0.0) * dx * dy;
  EXPECT_NEAR(mass, 1e-3, 1e-9 * 1e-3);

  const VtkContents v = read_vtk_xml(run / "render" / "maps" / "map_0001_density_column.vti");
  EXPECT_EQ(v.type, "ImageData");
  EXPECT_EQ(v.dimensions, (std::array<int, 3>{49, 49, 1}));  // points: pixels are the cells
  EXPECT_EQ(v.cells, 48u * 48u);
  EXPECT_NEAR(v.origin[0], m.extent[0], 1e-12);
  EXPECT_NEAR(v.origin[1], m.extent[2], 1e-12);
  EXPECT_NEAR(v.spacing[0], dx, 1e-12);
  ASSERT_EQ(v.cell_arrays.size(), 1u);
  EXPECT_EQ(v.cell_arrays[0].name, "Density");
  EXPECT_EQ(v.cell_arrays[0].values, m.values);
  EXPECT_TRUE(has_string(v, "Kind=column"));
  EXPECT_TRUE(has_string(v, "Units=" + s.units.label({-2, 1, 0})));
  EXPECT_TRUE(has_string(v, "LengthUnit=" + s.units.label(dim::length)));
  ASSERT_FALSE(v.field_arrays.empty());
  EXPECT_EQ(v.field_arrays[0].name, "TimeValue");
  EXPECT_EQ(v.field_arrays[0].values[0], s.time);

  const std::string pvd = text(run / "render" / "maps.pvd");
  EXPECT_NE(pvd.find("maps/map_0000_density_column.vti"), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("maps/map_0001_density_column.vti"), std::string::npos) << pvd;
}

// A slice along x lies in the (y, z) plane at the slice position; its values are densities.
TEST(MapData, SliceAlongXLiesInTheYZPlane) {
  const fs::path run = testing::make_run("map_slice", {1, 800, 10});
  RenderOptions o = small_options();
  o.mode = maps::Mode::slice;
  o.axis = maps::Axis::x;
  o.field = "Pressure";
  const RenderSummary sum = render_run(run, o);
  EXPECT_EQ(sum.map_files.size(), 3u);  // .h5, .vti, maps.pvd
  const io::MapFile m = io::read_map(run / "render" / "maps" / "map_0000_pressure_slice.h5");
  EXPECT_EQ(m.kind, "slice");
  EXPECT_EQ(m.projection_axis, "x");
  EXPECT_EQ(m.plane_axes[0], "y");
  EXPECT_EQ(m.plane_axes[1], "z");
  EXPECT_TRUE(m.weight.empty());
  EXPECT_EQ(m.dim.length, -1);  // pressure M L^-1 T^-2
  EXPECT_EQ(m.dim.time, -2);
  const VtkContents v = read_vtk_xml(run / "render" / "maps" / "map_0000_pressure_slice.vti");
  EXPECT_EQ(v.dimensions, (std::array<int, 3>{1, 49, 49}));
  EXPECT_NEAR(v.origin[0], m.plane_position, 1e-12);
  EXPECT_NEAR(v.origin[1], m.extent[0], 1e-12);
  EXPECT_NEAR(v.origin[2], m.extent[2], 1e-12);
  ASSERT_EQ(v.cell_arrays.size(), 1u);
  EXPECT_EQ(v.cell_arrays[0].values, m.values);
}

TEST(MapData, OptionsSwitchTheFilesOff) {
  const fs::path run = testing::make_run("map_off", {1, 500, 5});
  RenderOptions o = small_options();
  o.vtk = false;  // .h5 only
  RenderSummary sum = render_run(run, o);
  ASSERT_EQ(sum.map_files.size(), 1u);
  EXPECT_EQ(sum.map_files[0].extension(), ".h5");
  EXPECT_FALSE(fs::exists(run / "render" / "maps.pvd"));
  fs::remove_all(run / "render");
  o.map_data = false;
  sum = render_run(run, o);
  EXPECT_TRUE(sum.map_files.empty());
  EXPECT_FALSE(fs::exists(run / "render" / "maps"));
  // Grid mode writes its 3D grid, not a 2D map file.
  o.map_data = true;
  o.mode = maps::Mode::grid;
  o.resolution = 16;
  EXPECT_TRUE(render_run(run, o).map_files.empty());
}

}  // namespace
}  // namespace orbita::render
