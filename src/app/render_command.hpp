#pragma once
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

namespace orbita::app {

struct RenderArgs {
  std::filesystem::path run_dir;
  std::string field, mode, axis, range, cmap, weight;
  int resolution = 0;
  int grid_side = 0;                   // 0 = automatic
  double orbit = 360, elevation = 25;  // 3D camera (degrees), RenderOptions' defaults
  bool log = false, linear = false, movie = false, vtk = true, map_data = true, shepard = false;
};

void add_render_options(CLI::App& cmd, RenderArgs& a);
int render_command(const RenderArgs& a);

}  // namespace orbita::app
