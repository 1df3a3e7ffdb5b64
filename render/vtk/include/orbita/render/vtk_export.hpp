#pragma once
// VTK XML files for ParaView/VisIt: particles as .vtu (binary, zlib-compressed, every field of the
// group as a point array, vertex cells), a .pvd collection with snapshot times, orbits as a .vtp
// of one polyline per body, 3D grids and 2D maps as .vti. Every file is written under a temporary
// name and renamed into place (io::AtomicFile).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "orbita/core/field.hpp"
#include "orbita/io/map_file.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/grid3d.hpp"

namespace orbita::render {

// Writes every field of `group` ("Coordinates" gives the points; 3-component fields become
// vector arrays, "ParticleIDs" is added from the ids). Throws InputError when "Coordinates" is
// missing, FileError when writing fails.
void write_vtu(const std::filesystem::path& path, const ParticleGroupView& group);

struct PvdEntry {
  double time = 0;
  int part = 0;      // 0 gas, 1 point masses, 2 dark matter, 3 stars
  std::string file;  // relative to the .pvd
};
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

// One polyline per body from /orbits, point arrays "Time"; cell array "BodyIndex"; body names as
// field data "BodyNames". Does nothing useful (writes an empty file) for a run without orbits.
void write_orbits_vtp(const std::filesystem::path& path, const io::Timeseries& ts);

// A cell-centred grid as .vti: `g.v` becomes the point array `name` on the cell centres.
void write_vti(const std::filesystem::path& path, const maps::Grid3D& g, const std::string& name);

// A 2D map as image data one cell thick along the line of sight, placed in 3D where it lies
// (pixels in the image plane, at m.plane_position along the line of sight), so that it overlays
// the particles of the .vtu files: the values are the cell array named m.field; field data
// holds TimeValue (code units) and the strings Quantity, Units, Kind, ProjectionAxis, LengthUnit
// and TimeUnit ("name=value").
void write_map_vti(const std::filesystem::path& path, const io::MapFile& m);

// What a VTK XML file holds, read back with VTK's readers (for tests and inspection).
struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // tuples x components
};
struct VtkContents {
  std::string type;  // "UnstructuredGrid", "PolyData" or "ImageData"
  std::size_t points = 0, cells = 0;
  std::vector<double> coordinates;  // points x 3
  std::vector<VtkArray> point_arrays, cell_arrays, field_arrays;
  std::vector<std::string> field_strings;  // string arrays of the field data, concatenated
  std::array<int, 3> dimensions{0, 0, 0};  // ImageData only
  std::array<double, 3> origin{0, 0, 0}, spacing{0, 0, 0};
};
// Reads .vtu, .vtp or .vti. Throws FileError when VTK cannot read it.
VtkContents read_vtk_xml(const std::filesystem::path& path);

}  // namespace orbita::render
