#pragma once
// `orbita render RUN_DIR`: reads every snapshot and the time series of a run and writes
// RUN_DIR/render/:
//   N-body runs:  orbits_NNNN.png (trails, bodies, time stamp, scale bar)
//   gas runs:     FIELD_MODE_NNNN.png (colour map with colour bar, point masses and trails over it;
//                 one colour range for the whole run), grid mode also vtk/FIELD_grid_NNNN.vti;
//                 slice and column maps also maps/map_NNNN_FIELD_MODE.h5 and, with --vtk, .vti
//                 and maps.pvd (map_outputs.hpp; --no-map-data: none)
//   Sod runs (setup.type = "sod") and --mode profile: profile_NNNN.png (rho, P, v_x, u against x,
//                 with the exact Riemann solution for Sod)
//   centred runs (setup.type = "sedov", "toy_star", "evrard", "cloud"), in every mode:
//                 radial_profile_NNNN.png (density, radial velocity, pressure, entropy
//                 P / rho^gamma against the distance from the centre: particles as points, their
//                 binned mean as a line, and the Sedov-Taylor or toy star solution as a line;
//                 maps/radial_profile.hpp)
//   galaxy runs (dark matter /PartType1 or stars /PartType4), in every mode (galaxy_outputs.hpp):
//                 galaxy_{gas,stars,dark_matter}_NNNN.png (surface density face-on and edge-on),
//                 galaxy_composite_NNNN.png (gas and stars blended), rotation_curve_NNNN.png, and
//                 galaxy_movie.mp4 of the composites (without --movie; needs ffmpeg)
//   --vtk:        vtk/gas_NNNN.vtu, vtk/points_NNNN.vtu, vtk/dark_matter_NNNN.vtu,
//                 vtk/stars_NNNN.vtu (pvd parts 0, 1, 2, 3), snapshots.pvd, orbits.vtp
//   --movie:      movie.mp4 from the PNG frames rendered (needs the ffmpeg program)
//   timeseries.h5 present: energy_components.png (kinetic, thermal, potential, total energy
//                 against time), energy_error.png, angular_momentum_error.png (unless L is
//                 exactly conserved) and, with orbits, eccentricity.png
// A snapshot that cannot be read or drawn (maps::snapshot_damage) is named with the reason on
// stderr and skipped: the others are rendered, and the summary lists it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orbita/render/options.hpp"

namespace orbita::render {

struct DamagedFile {
  std::filesystem::path path;
  std::string reason;
};

struct RenderSummary {
  std::size_t snapshots = 0;                      // snapshot files in the run directory
  std::vector<std::filesystem::path> pictures;    // PNG frames and plots
  std::vector<std::filesystem::path> vtk_files;   // .vtu/.vtp/.vti/.pvd
  std::vector<std::filesystem::path> map_files;   // maps/*.h5 and *.vti, maps.pvd
  std::filesystem::path movie;                    // empty when none was made
  std::filesystem::path galaxy_movie;             // galaxy runs: the composites' movie
  std::vector<std::string> notes;                 // e.g. "ffmpeg not found: no movie"
  std::vector<DamagedFile> damaged;               // snapshots skipped, in index order
  std::optional<DamagedFile> damaged_timeseries;  // timeseries.h5 present but unreadable
};

// "2 of 5 snapshots could not be read: snapshot_0001.h5, snapshot_0003.h5" (and the time series
// when it could not be read); empty when nothing was damaged.
std::string damage_summary(const RenderSummary& s);

// Throws InputError for bad options, a missing run directory or one without a readable snapshot,
// FileError for unwritable outputs, RunError when no OpenGL context can be created. Damaged
// snapshots (and a damaged time series) do not throw: they are reported on stderr as they are
// found and listed in the summary.
RenderSummary render_run(const std::filesystem::path& run_dir, const RenderOptions& options);

}  // namespace orbita::render
