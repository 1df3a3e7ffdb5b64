#pragma once
// The report's pictures, drawn with orbita::render (VTK, off-screen): the energy error of every
// variant in one chart (log y), the profiles against the analytic solution (one chart per
// quantity), and a map of every variant at its last snapshot, one colour scale for all (column
// density for gas in 2D and 3D, orbits and trails for point masses). Without the render module
// (ORBITA_WITH_RENDER=OFF) no picture is drawn and a note says so.
#include <filesystem>
#include <string>
#include <vector>

#include "orbita/compare/measures.hpp"
#include "orbita/compare/profiles.hpp"
#include "orbita/compare/report.hpp"

namespace orbita::compare {

struct PlotRun {
  std::string name;
  std::filesystem::path dir;
  const Measures* measures;
};

// Whether this build draws pictures.
bool pictures_available();

// Writes the PNGs into `dir` and returns them as figures: the energy chart of `runs`, the maps of
// `map_runs` (those at the same time); what could not be drawn goes to `notes`.
std::vector<Figure> draw_figures(const std::vector<PlotRun>& runs,
                                 const std::vector<PlotRun>& map_runs,
                                 const std::vector<ProfileChart>& profiles,
                                 const std::filesystem::path& dir, std::vector<std::string>& notes);

}  // namespace orbita::compare
