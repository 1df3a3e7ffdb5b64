// 2D map files (orbita/io/map_file.hpp): what is written is read back, atomically.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/io/map_file.hpp"
#include "orbita/test_support/scratch.hpp"

namespace orbita::io {
namespace {

namespace fs = std::filesystem;

MapFile three_by_two() {
  MapFile m;
  m.field = "Velocities.x";
  m.quantity = "Velocities.x [AU (yr/2pi)^-1], mass-weighted";
  m.kind = "column";
  m.projection_axis = std::string("y");  // not = "y": GCC 12 -Wrestrict false positive at -O3
  m.plane_axes = {"x", "z"};
  m.weight = "mass";
  m.plane_position = 0.25;
  m.nx = 3, m.ny = 2;
  m.extent = {-1.5, 1.5, 0, 1};
  m.values = {1, 2, 3, 4, 5, 6};
  m.dim = dim::velocity;
  m.units = UnitSystem::solar();
  m.time = 6.25;
  m.snapshot = "snapshot_0007.h5";
  return m;
}

TEST(MapFile, RoundTripsValuesAxesAndUnits) {
  const fs::path dir = orbita_test::scratch_root() / "map";
  fs::remove_all(dir);
  const MapFile m = three_by_two();
  write_map(dir / "map.h5", m);  // creates the directory
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  const MapFile r = read_map(dir / "map.h5");
  EXPECT_EQ(r.values, m.values);
  EXPECT_EQ(r.nx, 3);
  EXPECT_EQ(r.ny, 2);
  EXPECT_EQ(r.extent, m.extent);
  EXPECT_EQ(r.x(), (std::vector<double>{-1, 0, 1}));
  EXPECT_EQ(r.y(), (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(r.plane_axes, m.plane_axes);
  EXPECT_EQ(r.field, m.field);
  EXPECT_EQ(r.quantity, m.quantity);
  EXPECT_EQ(r.kind, m.kind);
  EXPECT_EQ(r.projection_axis, m.projection_axis);
  EXPECT_EQ(r.weight, m.weight);
  EXPECT_EQ(r.snapshot, m.snapshot);
  EXPECT_EQ(r.units.name, m.units.name);
  EXPECT_EQ(r.plane_position, 0.25);
  EXPECT_EQ(r.time, 6.25);
  EXPECT_EQ(r.dim.length, 1);
  EXPECT_EQ(r.dim.time, -1);
  EXPECT_EQ(r.units.length_cgs, m.units.length_cgs);
  fs::remove_all(dir);
}

TEST(MapFile, BadMapsAndFilesAreErrors) {
  MapFile m = three_by_two();
  m.values.pop_back();
  const fs::path p = orbita_test::scratch_root() / "badmap";
  EXPECT_THROW(write_map(p / "m.h5", m), InputError);
  EXPECT_FALSE(fs::exists(p / "m.h5"));
  try {
    read_map(p / "none.h5");
    FAIL() << "a missing file was read";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("none.h5"), std::string::npos) << e.what();
  }
  fs::remove_all(p);
}

}  // namespace
}  // namespace orbita::io
