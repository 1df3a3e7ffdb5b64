// Profile plots (profile_plotter.hpp) with VTK's 2D charts: one vtkChartXY per quantity, drawn one
// after the other in the off-screen window and tiled 2 x 2. Particles as blue dots, the exact
// solution as a vermillion line, the binned mean as a black line over both.
#include "profile_plotter.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "orbita/maps/profile.hpp"

namespace orbita::render::detail {
namespace {

vtkSmartPointer<vtkTable> make_table(const std::vector<double>& x, const std::vector<double>& y,
                                     const std::string& name) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> ax, ay;
  ax->SetName("x");
  ay->SetName(name.c_str());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ax->InsertNextValue(x[i]);
    ay->InsertNextValue(y[i]);
  }
  table->AddColumn(ax);
  table->AddColumn(ay);
  return table;
}

// Bounds of the values drawn in a panel (particles, mean and exact line).
std::pair<double, double> value_range(const maps::ProfilePanel& p) {
  double lo = 1e300, hi = -1e300;
  for (const auto* v : {&p.y, &p.mean_y, &p.ex_y})
    for (double y : *v) lo = std::min(lo, y), hi = std::max(hi, y);
  return {lo, hi};
}

maps::RgbImage draw_panel(OffscreenContext& ctx, const maps::ProfilePanel& p,
                          const std::string& time_label) {
  vtkRenderWindow* win = ctx.window();
  win->GetRenderers()->RemoveAllItems();
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(win);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(p.title + "   " + time_label);
  chart->GetTitleProperties()->SetFontSize(14);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(p.x_label);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(p.y_label);
  const bool mean = p.mean_x.size() >= 2, exact = p.ex_x.size() >= 2;
  chart->SetShowLegend(mean || exact);
  // Headroom above the data for the legend (top centre), so that it hides no particles.
  const auto [lo, hi] = value_range(p);
  // A flat panel (the toy star's entropy K, to rounding; v_r = 0 at rest) gets a range of 20 % of
  // its value (or 1 about 0), not one whose ticks all read the same.
  const double size = std::max(std::abs(lo), std::abs(hi));
  const double span = hi - lo > 1e-6 * size ? hi - lo : (size > 0 ? 0.2 * size : 1.0);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(lo - 0.05 * span, hi + 0.3 * span);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::CENTER);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  const auto particles = make_table(p.x, p.y, maps::kParticlesLegend);
  vtkPlot* dots = chart->AddPlot(vtkChart::POINTS);
  dots->SetInputData(particles, 0, 1);
  dots->SetColor(0, 114, 178, 255);  // Okabe-Ito blue, as the time-series charts
  if (auto* pts = vtkPlotPoints::SafeDownCast(dots)) {
    pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    // Thousands of particles: smaller marks, so that the lines over them stay readable.
    pts->SetMarkerSize(p.x.size() > 4000 ? 2.0 : 3.0);
  }
  vtkSmartPointer<vtkTable> binned, analytic;
  if (exact) {
    analytic = make_table(p.ex_x, p.ex_y, p.exact_name);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(analytic, 0, 1);
    line->SetColor(213, 94, 0, 255);  // vermillion
    line->SetWidth(2.0);
  }
  if (mean) {
    binned = make_table(p.mean_x, p.mean_y, maps::kMeanLegend);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(binned, 0, 1);
    // Dashed, so that the particles under it still show.
    line->SetColor(0, 0, 0, 255);
    line->SetWidth(2.0);
    line->GetPen()->SetLineType(vtkPen::DASH_LINE);
  }
  maps::RgbImage img = ctx.capture();
  win->GetRenderers()->RemoveAllItems();
  return img;
}

}  // namespace

ProfilePlotter::ProfilePlotter(int panel_width, int panel_height)
    : ctx_(panel_width, panel_height) {}

std::string time_label(const io::Snapshot& s) {
  char label[64];
  std::snprintf(label, sizeof label, "t = %.4g %s", s.units.display_time(s.time),
                s.units.display_time_label.c_str());
  return label;
}

maps::RgbImage ProfilePlotter::draw(const std::array<maps::ProfilePanel, 4>& panels,
                                    const std::string& label) {
  const int w = ctx_.width(), h = ctx_.height();
  maps::RgbImage out;
  out.width = 2 * w;
  out.height = 2 * h;
  out.rgb.assign(3 * std::size_t(out.width) * out.height, 255);
  for (int q = 0; q < 4; ++q) {
    if (panels[q].x.empty()) continue;
    const maps::RgbImage img = draw_panel(ctx_, panels[q], label);
    const int ox = (q % 2) * w, oy = (q / 2) * h;
    for (int j = 0; j < img.height && j < h; ++j)
      for (int i = 0; i < img.width && i < w; ++i)
        std::copy_n(img.pixel(i, j), 3, out.pixel(ox + i, oy + j));
  }
  return out;
}

maps::RgbImage ProfilePlotter::draw(const io::Snapshot& s) {
  return draw(maps::profile_panels(s), time_label(s));
}

}  // namespace orbita::render::detail
