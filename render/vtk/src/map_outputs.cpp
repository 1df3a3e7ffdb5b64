// Map data files beside the pictures (map_outputs.hpp).
#include "map_outputs.hpp"

#include <cctype>

#include "orbita/core/errors.hpp"

namespace orbita::render::detail {
namespace fs = std::filesystem;

namespace {

const char* axis_name(int a) {
  static const char* const names[] = {"x", "y", "z"};
  return names[a];
}

// The code-unit dimension of the map values.
Dimension map_dimension(const io::Snapshot& s, const RenderOptions& o) {
  const bool density = o.field == "Density";
  if (o.mode == maps::Mode::column && density)
    return o.weight == maps::ProjectionWeight::density ? dim::density : Dimension{-2, 1, 0};
  const auto dot = o.field.rfind('.');
  const io::Dataset* d = s.gas.find(dot == std::string::npos ? o.field : o.field.substr(0, dot));
  if (!d) throw InputError("render: gas has no field '" + o.field + "'");
  return d->info.dim;
}

}  // namespace

std::string map_stem(const std::string& label, const RenderOptions& o) {
  std::string f;
  for (char c : o.field)
    f += std::isalnum(static_cast<unsigned char>(c))
             ? char(std::tolower(static_cast<unsigned char>(c)))
             : '_';
  return "map_" + label + "_" + f + "_" + maps::to_string(o.mode);
}

io::MapFile map_file(const maps::GasMap& g, const io::Snapshot& s, const RenderOptions& o,
                     const maps::RunScan& scan, const fs::path& snapshot) {
  const maps::PlaneAxes ax = maps::plane_axes(o.axis);
  io::MapFile m;
  m.field = o.field;
  m.quantity = g.title;
  m.kind = maps::to_string(o.mode);
  m.projection_axis = maps::to_string(o.axis);
  m.plane_axes = {axis_name(ax.u), axis_name(ax.v)};
  if (o.mode == maps::Mode::column)
    m.weight = o.weight == maps::ProjectionWeight::density ? "density" : "mass";
  m.plane_position = scan.w0;
  m.nx = g.map.nx, m.ny = g.map.ny;
  m.extent = {g.map.x0, g.map.x1, g.map.y0, g.map.y1};
  m.values = g.map.v;
  m.dim = map_dimension(s, o);
  m.units = s.units;
  m.time = s.time;
  m.snapshot = snapshot.filename().string();
  return m;
}

MapOutputs::MapOutputs(const fs::path& render_dir, const RenderOptions& o)
    : render_dir_(render_dir), dir_(render_dir / "maps"), o_(o) {
  h5_ = o.map_data && (o.mode == maps::Mode::slice || o.mode == maps::Mode::column);
  vti_ = h5_ && o.vtk;
}

void MapOutputs::write(const io::MapFile& m, const std::string& label,
                       std::vector<fs::path>& written) {
  if (!h5_) return;
  const std::string stem = map_stem(label, o_);
  io::write_map(dir_ / (stem + ".h5"), m);
  written.push_back(dir_ / (stem + ".h5"));
  if (!vti_) return;
  write_map_vti(dir_ / (stem + ".vti"), m);
  written.push_back(dir_ / (stem + ".vti"));
  pvd_.push_back({m.time, 0, "maps/" + stem + ".vti"});
}

void MapOutputs::finish(std::vector<fs::path>& written) const {
  if (pvd_.empty()) return;
  write_pvd(render_dir_ / "maps.pvd", pvd_);
  written.push_back(render_dir_ / "maps.pvd");
}

}  // namespace orbita::render::detail
