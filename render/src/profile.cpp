// Profile plots (see profile.hpp) with VTK's 2D charts: one vtkChartXY per quantity, drawn one
// after the other in the off-screen window and tiled 2 x 2.
#include "profile.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "orbita/core/errors.hpp"

namespace orbita::render::detail {
namespace {

// A number of the resolved scene stored in the snapshot (every key is there, defaults filled in).
double number_parameter(const io::Snapshot& s, const std::string& key) {
  const std::string v = s.parameter(key);
  if (v.empty()) throw InputError("render: the snapshot's parameters lack " + key);
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    throw InputError("render: parameter " + key + " = " + v + " is not a number");
  }
}

const io::Dataset& need(const io::Snapshot& s, const std::string& name) {
  const io::Dataset* d = s.gas.find(name);
  if (!d) throw InputError("render: profile needs the gas dataset " + name);
  return *d;
}

struct Panel {
  std::string title, y_label;
  std::vector<double> x, y;        // particles
  std::vector<double> ex_x, ex_y;  // exact solution (may be empty)
};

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

RgbImage draw_panel(OffscreenContext& ctx, const Panel& p, const std::string& time_label) {
  vtkRenderWindow* win = ctx.window();
  win->GetRenderers()->RemoveAllItems();
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(win);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(p.title + "   " + time_label);
  chart->GetTitleProperties()->SetFontSize(14);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("x");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(p.y_label);
  chart->SetShowLegend(!p.ex_x.empty());
  // Headroom above the data for the legend (top centre), so that it hides no particles.
  double lo = 1e300, hi = -1e300;
  for (const auto* v : {&p.y, &p.ex_y})
    for (double y : *v) lo = std::min(lo, y), hi = std::max(hi, y);
  const double span = hi > lo ? hi - lo : std::max(1e-12, std::abs(hi));
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(lo - 0.05 * span, hi + 0.3 * span);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::CENTER);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  const auto particles = make_table(p.x, p.y, "SPH particles");
  vtkPlot* dots = chart->AddPlot(vtkChart::POINTS);
  dots->SetInputData(particles, 0, 1);
  dots->SetColor(0, 114, 178, 255);  // Okabe-Ito blue, as the time-series charts
  if (auto* pts = vtkPlotPoints::SafeDownCast(dots)) {
    pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    pts->SetMarkerSize(3.0);
  }
  vtkSmartPointer<vtkTable> exact;
  if (p.ex_x.size() >= 2) {
    exact = make_table(p.ex_x, p.ex_y, "exact Riemann");
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(exact, 0, 1);
    line->SetColor(213, 94, 0, 255);  // vermillion
    line->SetWidth(2.0);
  }
  RgbImage img = ctx.capture();
  win->GetRenderers()->RemoveAllItems();
  return img;
}

}  // namespace

bool is_shock_tube(const io::Snapshot& s) {
  return s.parameter("setup.type") == "\"sod\"";
}

std::optional<analysis::ExactRiemann> shock_tube_exact(const io::Snapshot& s) {
  if (!is_shock_tube(s)) return std::nullopt;
  const double gamma = number_parameter(s, "eos.gamma");
  const analysis::Primitive L{number_parameter(s, "setup.rho_left"), 0.0,
                              number_parameter(s, "setup.P_left")};
  const analysis::Primitive R{number_parameter(s, "setup.rho_right"), 0.0,
                              number_parameter(s, "setup.P_right")};
  return analysis::ExactRiemann(L, R, gamma);
}

analysis::Primitive tube_exact(const analysis::ExactRiemann& ex,
                               const analysis::ExactRiemann& mirror, double x, double t) {
  // At t = 0 the similarity variable is +-infinity on either side of each interface.
  auto xi = [t](double d) { return t > 0 ? d / t : (d < 0 ? -1e300 : 1e300); };
  if (x > 0.5) return mirror.sample(xi(x - 1.0));
  if (x < -0.5) return mirror.sample(xi(x + 1.0));
  return ex.sample(xi(x));
}

ProfilePlotter::ProfilePlotter(int panel_width, int panel_height)
    : ctx_(panel_width, panel_height) {}

RgbImage ProfilePlotter::draw(const io::Snapshot& s) {
  if (s.gas.count == 0) throw InputError("render: profile needs gas particles");
  const io::Dataset& pos = need(s, "Coordinates");
  const std::size_t n = s.gas.count;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = pos.values[i * pos.components];
  const auto ex = shock_tube_exact(s);

  Panel panels[4] = {{"Density", "rho", {}, {}, {}, {}},
                     {"Pressure", "P", {}, {}, {}, {}},
                     {"Velocity", "v_x", {}, {}, {}, {}},
                     {"Internal energy", "u", {}, {}, {}, {}}};
  const char* names[4] = {"Density", "Pressure", "Velocities", "InternalEnergy"};
  for (int q = 0; q < 4; ++q) {
    const io::Dataset* d = s.gas.find(names[q]);
    if (!d) continue;  // e.g. no pressure in an isothermal run: an empty panel
    panels[q].x = x;
    panels[q].y.resize(n);
    for (std::size_t i = 0; i < n; ++i) panels[q].y[i] = d->values[i * d->components];
  }
  need(s, "Density");
  if (ex) {
    const analysis::Primitive L = ex->sample(-1e300), R = ex->sample(1e300);
    const analysis::ExactRiemann mirror(R, L, ex->gamma());
    const double x0 = *std::min_element(x.begin(), x.end());
    const double x1 = *std::max_element(x.begin(), x.end());
    constexpr int kSamples = 2000;  // line resolution: << the smallest smoothing length drawn
    for (int k = 0; k <= kSamples; ++k) {
      const double xk = x0 + (x1 - x0) * k / kSamples;
      const analysis::Primitive e = tube_exact(*ex, mirror, xk, s.time);
      const double values[4] = {e.rho, e.P, e.u, e.P / ((ex->gamma() - 1) * e.rho)};
      for (int q = 0; q < 4; ++q) {
        panels[q].ex_x.push_back(xk);
        panels[q].ex_y.push_back(values[q]);
      }
    }
  }
  char label[64];
  std::snprintf(label, sizeof label, "t = %.4g %s", s.units.display_time(s.time),
                s.units.display_time_label.c_str());
  const int w = ctx_.width(), h = ctx_.height();
  RgbImage out;
  out.width = 2 * w;
  out.height = 2 * h;
  out.rgb.assign(3 * std::size_t(out.width) * out.height, 255);
  for (int q = 0; q < 4; ++q) {
    if (panels[q].x.empty()) continue;
    const RgbImage img = draw_panel(ctx_, panels[q], label);
    const int ox = (q % 2) * w, oy = (q / 2) * h;
    for (int j = 0; j < img.height && j < h; ++j)
      for (int i = 0; i < img.width && i < w; ++i)
        std::copy_n(img.pixel(i, j), 3, out.pixel(ox + i, oy + j));
  }
  return out;
}

}  // namespace orbita::render::detail
