#pragma once
// `orbita render RUN_DIR`: reads every snapshot and the time series of a run and writes
// RUN_DIR/render/:
//   N-body runs:  orbits_NNNN.png (trails, bodies, time stamp, scale bar)
//   gas runs:     FIELD_MODE_NNNN.png (colour map with colour bar, point masses and trails over it;
//                 one colour range for the whole run), grid mode also vtk/FIELD_grid_NNNN.vti
//   Sod runs (setup.type = "sod") and --mode profile: profile_NNNN.png (rho, P, v_x, u against x,
//                 with the exact Riemann solution for Sod)
//   --vtk:        vtk/gas_NNNN.vtu, vtk/points_NNNN.vtu, snapshots.pvd, orbits.vtp
//   --movie:      movie.mp4 from the PNG frames (needs the ffmpeg program)
//   timeseries.h5 present: energy_error.png and, with orbits, eccentricity.png
#include <filesystem>
#include <string>
#include <vector>

#include "orbita/render/options.hpp"

namespace orbita::render {

struct RenderSummary {
  std::size_t snapshots = 0;
  std::vector<std::filesystem::path> pictures;   // PNG frames and plots
  std::vector<std::filesystem::path> vtk_files;  // .vtu/.vtp/.vti/.pvd
  std::filesystem::path movie;                   // empty when none was made
  std::vector<std::string> notes;                // e.g. "ffmpeg not found: no movie"
};

// Throws InputError for bad options, a missing run directory or one without snapshots, FileError
// for unreadable inputs or unwritable outputs, RunError when no OpenGL context can be created.
RenderSummary render_run(const std::filesystem::path& run_dir, const RenderOptions& options);

}  // namespace orbita::render
