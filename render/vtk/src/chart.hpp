#pragma once
// Line charts of time series (orbita/render/plot.hpp) with VTK's 2D context (vtkChartXY), drawn
// into the off-screen window.
#include "orbita/maps/rgb_image.hpp"
#include "orbita/render/plot.hpp"
#include "osmesa_context.hpp"

namespace orbita::render::detail {

// White background, one line per series (Okabe-Ito colours), legend when asked or when there is
// more than one series; log_y plots log10(y) of the positive values on a linear axis.
maps::RgbImage draw_plot(OffscreenContext& ctx, const PlotSpec& spec);

}  // namespace orbita::render::detail
