// Time-series charts with VTK's 2D context (vtkChartXY), in the off-screen window.
#include "chart.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace orbita::render::detail {

maps::RgbImage draw_plot(OffscreenContext& ctx, const PlotSpec& spec) {
  vtkRenderWindow* win = ctx.window();
  win->GetRenderers()->RemoveAllItems();
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(win);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(spec.x_label);
  // Log plots show log10(y) on a linear axis: VTK 9.1's log axes drop the lines of vtkPlotLine.
  auto plotted = [&](double y) { return spec.log_y ? std::log10(y) : y; };
  // VTK 9.1's charts draw no line whose values vary by less than ~1e-2 of their size (a circular
  // orbit's energies): such a plot shows y - offset, the offset given in the axis title.
  double lo = 1e300, hi = -1e300;
  for (const Series& s : spec.series)
    for (double y : s.y)
      if (!spec.log_y || y > 0) lo = std::min(lo, plotted(y)), hi = std::max(hi, plotted(y));
  const double size = std::max(std::abs(lo), std::abs(hi));
  double offset = hi >= lo && hi - lo < 1e-2 * size ? 0.5 * (lo + hi) : 0.0;
  if (offset != 0 && hi > lo) {
    // A round offset: the middle to a multiple of the power of ten above the spread.
    const double unit = std::pow(10.0, std::ceil(std::log10(hi - lo)));
    offset = std::round(offset / unit) * unit;
  }
  std::string y_title = spec.log_y ? "log10 " + spec.y_label : spec.y_label;
  if (offset != 0) {
    char text[64];
    std::snprintf(text, sizeof text, " - (%.10g)", offset);
    y_title += text;
  }
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(y_title);
  chart->SetShowLegend(spec.show_legend || spec.series.size() > 1);
  if (spec.y_range || offset != 0) {
    // A flat plot (hi = lo) gets +-1e-3 of its size (or +-1) around its value.
    const double pad = hi > lo ? 0.0 : (size > 0 ? 1e-3 * size : 1.0);
    const auto [r0, r1] = spec.y_range.value_or(std::make_pair(lo - pad, hi + pad));
    vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(r0 - offset, r1 - offset);
  }
  // Okabe-Ito palette, as in the frames.
  const unsigned char colours[][3] = {{0, 114, 178},   {230, 159, 0}, {0, 158, 115},
                                      {204, 121, 167}, {213, 94, 0},  {86, 180, 233},
                                      {240, 228, 66},  {0, 0, 0}};
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& s = spec.series[k];
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(spec.x_label.c_str());
    y->SetName(s.name.c_str());
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (spec.log_y && !(s.y[i] > 0)) continue;
      x->InsertNextValue(s.x[i]);
      y->InsertNextValue(plotted(s.y[i]) - offset);
    }
    if (x->GetNumberOfTuples() < 2) continue;
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const auto* c = colours[std::size_t(s.colour >= 0 ? s.colour : int(k)) % 8];
    line->SetColor(c[0], c[1], c[2], 255);
    line->SetWidth(2.0);
    if (s.dashed) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    tables.push_back(table);
  }
  maps::RgbImage img = ctx.capture();
  win->GetRenderers()->RemoveAllItems();
  return img;
}

}  // namespace orbita::render::detail
