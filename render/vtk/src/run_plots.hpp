#pragma once
// Diagnostics plots of a run's time series: relative energy error and eccentricities.
#include <filesystem>
#include <vector>

#include "orbita/core/units.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/render/frames.hpp"

namespace orbita::render::detail {

// energy_error.png (|E - E0| / |E0| against time, log scale) when there are diagnostics rows;
// eccentricity.png (one line per orbiting body) when there are orbit rows. Appends the files.
void write_run_plots(FrameRenderer& frames, const io::Timeseries& ts, const UnitSystem& units,
                     const std::filesystem::path& dir, std::vector<std::filesystem::path>& written);

}  // namespace orbita::render::detail
