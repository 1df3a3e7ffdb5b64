// 2D maps as HDF5 files (map_file.hpp): written under a temporary name and renamed.
#include "orbita/io/map_file.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "h5/h5.hpp"
#include "h5/seal.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/atomic_file.hpp"
#include "snapshot/units_group.hpp"

namespace orbita::io {
namespace {

std::vector<double> centres(double lo, double hi, int n) {
  std::vector<double> c(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) c[std::size_t(i)] = lo + (i + 0.5) * (hi - lo) / n;
  return c;
}

void write_axis(const h5::Group& root, const char* name, const std::vector<double>& c,
                const std::string& axis, const UnitSystem& u) {
  root.write(name, {c.size()}, c.data());
  write_dataset_units(root, name, dim::length, "Pixel centres along the " + axis + " axis", u);
  root.dataset_attr(name, "axis", axis);
}

}  // namespace

std::vector<double> MapFile::x() const {
  return centres(extent[0], extent[1], nx);
}
std::vector<double> MapFile::y() const {
  return centres(extent[2], extent[3], ny);
}

void write_map(const std::filesystem::path& path, const MapFile& m) {
  if (m.nx <= 0 || m.ny <= 0 || m.values.size() != std::size_t(m.nx) * std::size_t(m.ny))
    throw InputError(fmt::format("write_map {}: {} values for {} x {} pixels", path.string(),
                                 m.values.size(), m.nx, m.ny));
  AtomicFile out(path);
  {
    h5::File f = h5::File::create(out.temp_path(), /*sealed=*/true);
    h5::Group root(f);
    root.write("map", {hsize_t(m.ny), hsize_t(m.nx)}, m.values.data());
    write_dataset_units(root, "map", m.dim, m.quantity, m.units);
    write_axis(root, "x", m.x(), m.plane_axes[0], m.units);
    write_axis(root, "y", m.y(), m.plane_axes[1], m.units);
    write_units_group(root, m.units);
    root.attr("field", m.field);
    root.attr("quantity", m.quantity);
    root.attr("kind", m.kind);
    root.attr("projection_axis", m.projection_axis);
    if (!m.weight.empty()) root.attr("weight", m.weight);
    root.attr("plane_position", m.plane_position);
    root.attr("units", m.units.label(m.dim));
    root.attr("length_units", m.units.label(dim::length));
    root.attr("time", m.time);
    root.attr("time_units", m.units.label(dim::time));
    root.attr("time_display", m.units.display_time(m.time));
    root.attr("time_display_units", m.units.display_time_label);
    root.attr("extent", std::vector<double>(m.extent.begin(), m.extent.end()));
    root.attr("pixel_size", std::vector<double>{(m.extent[1] - m.extent[0]) / m.nx,
                                                (m.extent[3] - m.extent[2]) / m.ny});
    root.attr("snapshot", m.snapshot);
    root.attr("Code", std::string("Orbita"));
    f.flush();
  }
  h5::seal(out.temp_path());  // the file is closed: checksum it before it is renamed in place
  out.commit();
}

MapFile read_map(const std::filesystem::path& path) {
  h5::File f = h5::File::open_read(path);
  h5::Group root(f);
  MapFile m;
  std::vector<hsize_t> dims;
  m.values = root.read_doubles("map", &dims);
  if (dims.size() != 2) root.fail("dataset map is not 2D");
  m.ny = static_cast<int>(dims[0]);
  m.nx = static_cast<int>(dims[1]);
  m.dim.length = static_cast<int>(root.dataset_attr_double("map", "U_L exponent"));
  m.dim.mass = static_cast<int>(root.dataset_attr_double("map", "U_M exponent"));
  m.dim.time = static_cast<int>(root.dataset_attr_double("map", "U_t exponent"));
  m.plane_axes = {root.dataset_attr_string("x", "axis"), root.dataset_attr_string("y", "axis")};
  m.units = read_units_group(root);
  m.field = root.attr_string("field");
  m.quantity = root.attr_string("quantity");
  m.kind = root.attr_string("kind");
  m.projection_axis = root.attr_string("projection_axis");
  if (root.has_attr("weight")) m.weight = root.attr_string("weight");
  m.plane_position = root.attr_double("plane_position");
  m.time = root.attr_double("time");
  m.snapshot = root.attr_string("snapshot");
  const std::vector<double> e = root.attr_doubles("extent");
  if (e.size() != 4) root.fail("attribute extent must have 4 entries");
  for (int k = 0; k < 4; ++k) m.extent[std::size_t(k)] = e[std::size_t(k)];
  return m;
}

}  // namespace orbita::io
