#pragma once
// Diagnostics plots of a run's time series: energy components, relative energy and angular
// momentum errors, eccentricities.
#include <filesystem>
#include <vector>

#include "orbita/core/units.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/render/frames.hpp"

namespace orbita::render::detail {

// energy_components.png (kinetic, thermal, potential where non-zero, and total energy against
// time, linear scale) and energy_error.png (|E - E0| / |E0| against time, log scale) when there
// are diagnostics rows; angular_momentum_error.png unless L is exactly conserved;
// eccentricity.png (one line per orbiting body) when there are orbit rows. Appends the files.
void write_run_plots(FrameRenderer& frames, const io::Timeseries& ts, const UnitSystem& units,
                     const std::filesystem::path& dir, std::vector<std::filesystem::path>& written);

}  // namespace orbita::render::detail
