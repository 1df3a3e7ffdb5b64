#pragma once
// Line plots of time series (VTK charts), drawn off-screen by FrameRenderer::plot.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orbita::render {

struct Series {
  std::string name;
  std::vector<double> x, y;
  // Colour: index into the charts' palette (Okabe-Ito blue, orange, green, pink, vermillion, sky
  // blue, yellow, black); -1: the series' position in the plot.
  int colour = -1;
  bool dashed = false;  // e.g. an analytic curve beside the measured one of the same colour
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_y = false;  // non-positive values are dropped from log plots
  std::vector<Series> series;
  bool show_legend = false;  // the legend is also shown whenever there is more than one series
  // Fixed y range (lo < hi, in plotted units: log10 for log_y); automatic when not set.
  std::optional<std::pair<double, double>> y_range = std::nullopt;
};

}  // namespace orbita::render
