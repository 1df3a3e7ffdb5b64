#include "frame.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkDoubleArray.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkFloatArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>

namespace orbita::render::detail {
namespace {

// Distinct body colours (Okabe & Ito 2008 colour-blind-safe palette, brightened for dark
// backgrounds); body 0 (usually the star) is white-yellow.
constexpr double kBodyColours[][3] = {{1.0, 0.95, 0.6},  {0.34, 0.71, 0.91}, {0.9, 0.62, 0.0},
                                      {0.0, 0.62, 0.45}, {0.94, 0.89, 0.26}, {0.8, 0.47, 0.65},
                                      {0.84, 0.37, 0.0}, {0.6, 0.6, 1.0}};

// A polyline at depth z, or at the depths `w` (one per point) when given.
vtkSmartPointer<vtkActor> polyline_actor(const std::vector<Point2>& pts, const double* rgb,
                                         double z, float width, double opacity,
                                         const std::vector<double>* w = nullptr) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(vtkIdType(pts.size()));
  for (std::size_t k = 0; k < pts.size(); ++k) {
    points->InsertNextPoint(pts[k][0], pts[k][1], w && k < w->size() ? (*w)[k] : z);
    lines->InsertCellPoint(vtkIdType(k));
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkTextActor> text(const std::string& s, int x, int y, int size, bool right) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(s.c_str());
  t->GetPositionCoordinate()->SetCoordinateSystemToViewport();  // pixels in its renderer
  t->GetPositionCoordinate()->SetValue(x, y);
  t->GetTextProperty()->SetFontSize(size);
  t->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
  t->GetTextProperty()->SetJustification(right ? VTK_TEXT_RIGHT : VTK_TEXT_LEFT);
  return t;
}

vtkSmartPointer<vtkImageActor> background_actor(const FrameScene& s) {
  const maps::RgbImage& img = *s.background;
  vtkNew<vtkImageData> data;
  data->SetDimensions(img.width, img.height, 1);
  const double dx = (s.x1 - s.x0) / img.width, dy = (s.y1 - s.y0) / img.height;
  data->SetSpacing(dx, dy, 1);
  data->SetOrigin(s.x0 + dx / 2, s.y0 + dy / 2, -1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
  const std::size_t row = std::size_t(3) * img.width;
  for (int y = 0; y < img.height; ++y)
    std::memcpy(dst + row * y, img.rgb.data() + row * (img.height - 1 - y), row);
  auto actor = vtkSmartPointer<vtkImageActor>::New();
  actor->GetMapper()->SetInputData(data);
  actor->InterpolateOff();
  return actor;
}

// Font size in pixels for a picture `height` pixels tall (16 px at 512).
int font(int height, double at512) {
  return std::max(9, int(std::lround(at512 * height / 512.0)));
}

// Colour-bar ticks at round values: every decade (or every second, third ... when there are more
// than eight) of a log range, 1/2/5 x 10^k when it spans less than two decades, 1/2/5 x 10^k
// steps of a linear one. Empty when fewer than two fit.
std::vector<double> round_ticks(const maps::ColourScale& sc) {
  std::vector<double> t;
  if (!(sc.hi > sc.lo)) return t;
  if (sc.log) {
    if (!(sc.lo > 0)) return t;
    const int k0 = int(std::ceil(std::log10(sc.lo) - 1e-9)),
              k1 = int(std::floor(std::log10(sc.hi) + 1e-9));
    const int every = std::max(1, (k1 - k0 + 8) / 8);
    if (k1 - k0 >= 1) {
      for (int k = k0; k <= k1; k += every) t.push_back(std::pow(10.0, k));
    } else {  // less than two decades: 1, 2, 5 x 10^k
      for (int k = k0 - 1; k <= k1; ++k)
        for (double m : {1.0, 2.0, 5.0})
          if (const double x = m * std::pow(10.0, k);
              x >= sc.lo * (1 - 1e-9) && x <= sc.hi * (1 + 1e-9))
            t.push_back(x);
    }
  } else {
    const double raw = (sc.hi - sc.lo) / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = p;
    for (double m : {2.0, 5.0, 10.0})
      if (step < raw) step = m * p;
    for (double v = std::ceil(sc.lo / step - 1e-9) * step; v <= sc.hi * (1 + 1e-12) + 1e-300;
         v += step)
      t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  if (t.size() < 2) t.clear();
  return t;
}

vtkSmartPointer<vtkScalarBarActor> colour_bar(const FrameScene& s, int height, bool panel) {
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(256);
  for (int k = 0; k < 256; ++k) {
    const maps::Rgb c = maps::sample(s.cmap, k / 255.0);
    lut->SetTableValue(k, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
  }
  lut->SetRange(s.scale.lo, s.scale.hi);
  if (s.scale.log) lut->SetScaleToLog10();
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat(s.scale.log ? "%.2g" : "%.3g");
  if (const std::vector<double> ticks = round_ticks(s.scale); !ticks.empty()) {
    vtkNew<vtkDoubleArray> labels;
    for (double v : ticks) labels->InsertNextValue(v);
    bar->SetCustomLabels(labels);
    bar->UseCustomLabelsOn();
    bar->SetLabelFormat("%g");
  }
  bar->UnconstrainedFontSizeOn();
  bar->GetLabelTextProperty()->SetFontSize(font(height, 12));
  bar->GetLabelTextProperty()->ShadowOff();
  bar->GetLabelTextProperty()->ItalicOff();
  if (panel) {
    // In the side panel (its own viewport): bar on the left, labels right of it; the title is a
    // separate vertical text (see draw_frame).
    bar->SetPosition(0.08, 0.08);
    bar->SetWidth(0.55);
    bar->SetHeight(0.84);
    bar->SetBarRatio(0.35);
  } else {
    bar->SetTitle(s.colour_title.c_str());
    bar->GetTitleTextProperty()->SetFontSize(font(height, 12));
    bar->SetTextPositionToPrecedeScalarBar();
    bar->SetPosition(0.80, 0.12);
    bar->SetWidth(0.19);
    bar->SetHeight(0.74);
    bar->DrawBackgroundOn();
    bar->GetBackgroundProperty()->SetColor(0, 0, 0);
    bar->GetBackgroundProperty()->SetOpacity(0.45);
  }
  return bar;
}

// Particles as small shaded spheres (point sprites), coloured on the CPU with the run's scale.
vtkSmartPointer<vtkActor> cloud_actor(const FrameScene& s, int height) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> verts;
  const auto& xyz = *s.cloud;
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const vtkIdType id = points->InsertNextPoint(xyz[i][0], xyz[i][1], xyz[i][2]);
    verts->InsertNextCell(1, &id);
    const maps::Rgb c = maps::sample(s.cmap, s.scale.normalise((*s.cloud_values)[i]));
    colours->InsertNextTypedTuple(c.data());
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetVerts(verts);
  pd->GetPointData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(std::max(1.5f, 2.5f * float(height) / 512.0f));
  actor->GetProperty()->RenderPointsAsSpheresOn();
  return actor;
}

// Kernel-smoothed volume rendering: the grid's cell values mapped to [0, 1] by the run's scale
// (log or linear, fixed over the movie), then CPU ray casting (vtkFixedPointVolumeRayCastMapper:
// no GPU extensions needed, so it runs on OSMesa) with emission-absorption compositing. Colour
// from the colour map; opacity per unit length rises from 0 below t = 0.1 through 0.02 (t = 0.4)
// and 0.15 (t = 0.7) to 1 at t = 1, so the densest gas is opaque and the envelope a haze that
// the core shows through. The opacity unit distance is 1/60 of the view width, whatever the grid
// resolution.
vtkSmartPointer<vtkVolume> volume_actor(const FrameScene& s) {
  const maps::Grid3D& g = *s.volume;
  vtkNew<vtkImageData> data;
  data->SetDimensions(g.n[0], g.n[1], g.n[2]);
  data->SetSpacing(g.spacing(0), g.spacing(1), g.spacing(2));
  data->SetOrigin(g.lo[0] + 0.5 * g.spacing(0), g.lo[1] + 0.5 * g.spacing(1),
                  g.lo[2] + 0.5 * g.spacing(2));
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(vtkIdType(g.v.size()));
  for (std::size_t q = 0; q < g.v.size(); ++q)
    values->SetValue(vtkIdType(q), float(std::clamp(s.scale.normalise(g.v[q]), 0.0, 1.0)));
  data->GetPointData()->SetScalars(values);
  vtkNew<vtkColorTransferFunction> colour;
  for (int k = 0; k <= 32; ++k) {
    const maps::Rgb c = maps::sample(s.cmap, k / 32.0);
    colour->AddRGBPoint(k / 32.0, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.1, 0.0);
  opacity->AddPoint(0.4, 0.02);
  opacity->AddPoint(0.7, 0.15);
  opacity->AddPoint(1.0, 1.0);
  vtkNew<vtkVolumeProperty> prop;
  prop->SetColor(colour);
  prop->SetScalarOpacity(opacity);
  prop->SetInterpolationTypeToLinear();
  prop->ShadeOff();
  prop->SetScalarOpacityUnitDistance((g.hi[0] - g.lo[0]) / 60.0);
  vtkNew<vtkFixedPointVolumeRayCastMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetBlendModeToComposite();
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(float(0.5 * std::min({g.spacing(0), g.spacing(1), g.spacing(2)})));
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  return volume;
}

// Trails (polylines, in 3D at their depths when `in3d`) and bodies (dots) of the point masses.
void add_orbits(vtkRenderer* ren, const FrameScene& s, bool in3d) {
  for (std::size_t b = 0; b < s.trails.size(); ++b)
    if (s.trails[b].size() > 1)
      ren->AddActor(polyline_actor(s.trails[b], kBodyColours[b % 8], 0.0, 1.5f, 0.75,
                                   in3d && b < s.trails_w.size() ? &s.trails_w[b] : nullptr));
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    const std::vector<double> bw{b < s.bodies_w.size() ? s.bodies_w[b] : 0.5};
    auto a =
        polyline_actor({s.bodies[b]}, kBodyColours[b % 8], 0.5, 1.0f, 1.0, in3d ? &bw : nullptr);
    a->GetProperty()->SetPointSize(b == 0 ? 9.0f : 6.0f);
    a->GetProperty()->SetRepresentationToPoints();
    a->GetProperty()->RenderPointsAsSpheresOn();
    ren->AddActor(a);
  }
}

// Orthographic, fitting [x0, x1] x [y0, y1] exactly; for 3D views perspective, orbiting the
// centre of the extent at depth w0.
void set_camera(vtkRenderer* ren, const FrameScene& s, bool in3d) {
  vtkCamera* cam = ren->GetActiveCamera();
  cam->ParallelProjectionOn();
  const double cx = 0.5 * (s.x0 + s.x1), cy = 0.5 * (s.y0 + s.y1);
  cam->SetFocalPoint(cx, cy, 0);
  cam->SetPosition(cx, cy, 10);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(0.5 * (s.y1 - s.y0));
  cam->SetClippingRange(1, 20);
  if (in3d) {  // perspective, orbiting the centre
    const double size = s.x1 - s.x0;
    cam->ParallelProjectionOff();
    cam->SetFocalPoint(cx, cy, s.w0);
    cam->SetPosition(cx, cy, s.w0 + 1.9 * size);
    cam->SetViewAngle(30);
    cam->Elevation(s.elevation);
    cam->Azimuth(s.azimuth);
    cam->OrthogonalizeViewUp();
    ren->ResetCameraClippingRange();
  }
}

}  // namespace

std::pair<double, std::string> nice_scale_bar(double width, double length_per_code,
                                              const std::string& unit) {
  const double target = 0.2 * width * length_per_code;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  double m = 1;
  for (double c : {2.0, 5.0, 10.0})
    if (c * p <= target) m = c;
  const double len = m * p;
  std::ostringstream os;
  os << std::setprecision(3) << len << " " << unit;
  return {len / length_per_code, os.str()};
}

maps::RgbImage draw_frame(OffscreenContext& ctx, const FrameScene& s) {
  vtkRenderWindow* win = ctx.window();
  // One renderer per frame; the window keeps only this one.
  win->GetRenderers()->RemoveAllItems();
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.02, 0.02, 0.06);
  win->AddRenderer(ren);
  const int W = ctx.width(), H = ctx.height();
  const bool panel = s.colour_bar && W > H;
  const int MW = panel ? H : W;  // width of the map's viewport

  if (s.background) ren->AddActor(background_actor(s));
  if (s.cloud) ren->AddActor(cloud_actor(s, H));
  if (s.volume) ren->AddVolume(volume_actor(s));
  const bool in3d = s.three_d();
  add_orbits(ren, s, in3d);
  if (!s.time_label.empty())
    ren->AddActor2D(text(s.time_label, font(H, 10), H - font(H, 26), font(H, 16), false));
  if (!s.caption.empty())
    ren->AddActor2D(text(s.caption, MW - font(H, 10), H - font(H, 26), font(H, 16), true));
  if (s.scale_bar > 0 && !in3d) {
    const double bx = s.x0 + 0.05 * (s.x1 - s.x0), by = s.y0 + 0.05 * (s.y1 - s.y0);
    const double white[3] = {0.95, 0.95, 0.95};
    ren->AddActor(polyline_actor({{bx, by}, {bx + s.scale_bar, by}}, white, 0.6, 2.5f, 1.0));
    const int px = int(0.05 * MW), py = int(0.05 * H) + 6;
    ren->AddActor2D(text(s.scale_label, px, py, font(H, 14), false));
  }
  // Colour bar: in a side panel when the picture is wider than tall (the map keeps the left
  // H x H square), else over the map's right edge.
  vtkNew<vtkRenderer> side;
  if (panel) {
    ren->SetViewport(0, 0, double(H) / W, 1);
    side->SetViewport(double(H) / W, 0, 1, 1);
    side->SetBackground(0.02, 0.02, 0.06);
    side->AddActor2D(colour_bar(s, H, true));
    const int pw = W - H;
    auto title = text(s.colour_title, int(0.9 * pw), H / 2, font(H, 14), false);
    title->GetTextProperty()->SetOrientation(90);
    title->GetTextProperty()->SetJustificationToCentered();
    title->GetTextProperty()->SetVerticalJustificationToCentered();
    side->AddActor2D(title);
    win->AddRenderer(side);
  } else if (s.colour_bar) {
    ren->AddActor2D(colour_bar(s, H, false));
  }

  set_camera(ren, s, in3d);
  maps::RgbImage img = ctx.capture();
  win->RemoveRenderer(ren);
  if (panel) win->RemoveRenderer(side);
  return img;
}

}  // namespace orbita::render::detail
