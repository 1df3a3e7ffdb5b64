#pragma once
// One 2D map (a column projection or a slice of a gas field) as a small HDF5 file, the numbers
// behind a rendered picture, for numpy/h5py:
//   /map   (ny, nx) values, map[j, i] at (x[i], y[j]); attributes units, cgs_conversion,
//          U_L/U_M/U_t exponent, description
//   /x     (nx) pixel centres along the picture's horizontal axis; attributes units, axis ("x")
//   /y     (ny) pixel centres along the vertical axis; attributes units, axis ("y")
//   /Units the run's unit system (as in snapshots)
//   root attributes: field, quantity, kind ("column" | "slice"), projection_axis (line of sight,
//          "x" | "y" | "z"), weight (column maps: "mass" | "density"), plane_position (along the
//          line of sight: the slice's plane; for column maps where 3D viewers place the picture,
//          the gas centre of mass), units (of the map), time, time_units, time_display,
//          time_display_units, length_units, extent [x0, x1, y0, y1], pixel_size [dx, dy],
//          snapshot (file name of the source snapshot)
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "orbita/core/units.hpp"

namespace orbita::io {

struct MapFile {
  std::string field;                      // gas dataset mapped ("Density", "Velocities.x")
  std::string quantity;                   // what the values are ("Column density [M L^-2]")
  std::string kind;                       // "column" | "slice"
  std::string projection_axis;            // line of sight
  std::array<std::string, 2> plane_axes;  // horizontal, vertical ("x", "y")
  std::string weight;                     // column maps; empty for slices
  double plane_position = 0;              // along the line of sight (slice plane)
  int nx = 0, ny = 0;
  std::array<double, 4> extent{0, 1, 0, 1};  // x0, x1, y0, y1 (code length)
  std::vector<double> values;                // ny x nx, row j (y) major
  Dimension dim;                             // of the values
  UnitSystem units;
  double time = 0;       // code units
  std::string snapshot;  // source snapshot file name

  std::vector<double> x() const;  // pixel centres
  std::vector<double> y() const;
};

// Writes `path` atomically (temporary name, then rename). Throws InputError for an inconsistent
// map (values not nx x ny), FileError when writing fails.
void write_map(const std::filesystem::path& path, const MapFile& m);
// Reads a file written by write_map. Throws FileError naming the file on any problem.
MapFile read_map(const std::filesystem::path& path);

}  // namespace orbita::io
