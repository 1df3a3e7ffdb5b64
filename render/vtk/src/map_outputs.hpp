#pragma once
// The numbers behind each 2D map picture (slice and column modes), beside the PNGs:
//   render/maps/map_NNNN_FIELD_MODE.h5   the map, its axes, units, time (io::write_map)
//   render/maps/map_NNNN_FIELD_MODE.vti  the same map as ParaView image data (write_map_vti)
//   render/maps.pvd                      the .vti files with their times
#include <filesystem>
#include <string>
#include <vector>

#include "orbita/io/map_file.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/maps/gas_map.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/render/options.hpp"
#include "orbita/render/vtk_export.hpp"

namespace orbita::render::detail {

// "map_0007_density_column": the file stem of snapshot `label`'s map.
std::string map_stem(const std::string& label, const RenderOptions& o);

// The map of `g` as a file: values, extent and units (the dimension the mode and weight give the
// field: column density M L^-2, a slice or weighted mean the field's own).
io::MapFile map_file(const maps::GasMap& g, const io::Snapshot& s, const RenderOptions& o,
                     const maps::RunScan& scan, const std::filesystem::path& snapshot);

class MapOutputs {
 public:
  // Writes nothing unless o.map_data and the mode is slice or column; .vti files only with o.vtk.
  MapOutputs(const std::filesystem::path& render_dir, const RenderOptions& o);
  bool enabled() const { return h5_; }
  // Writes the .h5 (and .vti) of one map; adds the paths to `written`.
  void write(const io::MapFile& m, const std::string& label,
             std::vector<std::filesystem::path>& written);
  // maps.pvd of the .vti files written, if any.
  void finish(std::vector<std::filesystem::path>& written) const;

 private:
  std::filesystem::path render_dir_, dir_;
  const RenderOptions& o_;
  bool h5_ = false, vti_ = false;
  std::vector<PvdEntry> pvd_;
};

}  // namespace orbita::render::detail
