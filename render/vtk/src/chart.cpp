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

#include <cmath>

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
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(spec.log_y ? "log10 " + spec.y_label : spec.y_label);
  chart->SetShowLegend(spec.show_legend || spec.series.size() > 1);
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
      y->InsertNextValue(spec.log_y ? std::log10(s.y[i]) : s.y[i]);
    }
    if (x->GetNumberOfTuples() < 2) continue;
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const auto* c = colours[k % 8];
    line->SetColor(c[0], c[1], c[2], 255);
    line->SetWidth(2.0);
    tables.push_back(table);
  }
  maps::RgbImage img = ctx.capture();
  win->GetRenderers()->RemoveAllItems();
  return img;
}

}  // namespace orbita::render::detail
