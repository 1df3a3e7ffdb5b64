#include "orbita/maps/profile.hpp"

#include <algorithm>

#include "orbita/core/errors.hpp"
#include "orbita/maps/shock_tube.hpp"

namespace orbita::maps {
namespace {

const io::Dataset& need(const io::Snapshot& s, const std::string& name) {
  const io::Dataset* d = s.gas.find(name);
  if (!d) throw InputError("render: profile needs the gas dataset " + name);
  return *d;
}

// The exact solution of the tube on kSamples + 1 points over [x0, x1], into the panels' lines.
void add_exact_lines(const analysis::ExactRiemann& ex, double x0, double x1, double t,
                     std::array<ProfilePanel, 4>& panels) {
  const analysis::Primitive L = ex.sample(-1e300), R = ex.sample(1e300);
  const analysis::ExactRiemann mirror(R, L, ex.gamma());
  constexpr int kSamples = 2000;  // line resolution: << the smallest smoothing length drawn
  for (int k = 0; k <= kSamples; ++k) {
    const double xk = x0 + (x1 - x0) * k / kSamples;
    const analysis::Primitive e = tube_exact(ex, mirror, xk, t);
    const double values[4] = {e.rho, e.P, e.u, e.P / ((ex.gamma() - 1) * e.rho)};
    for (int q = 0; q < 4; ++q) {
      panels[q].ex_x.push_back(xk);
      panels[q].ex_y.push_back(values[q]);
    }
  }
}

}  // namespace

std::array<ProfilePanel, 4> profile_panels(const io::Snapshot& s) {
  if (s.gas.count == 0) throw InputError("render: profile needs gas particles");
  const io::Dataset& pos = need(s, "Coordinates");
  const std::size_t n = s.gas.count;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = pos.values[i * pos.components];
  const auto ex = shock_tube_exact(s);

  std::array<ProfilePanel, 4> panels;
  const char* titles[4] = {"Density", "Pressure", "Velocity", "Internal energy"};
  const char* symbols[4] = {"rho", "P", "v_x", "u"};
  const char* names[4] = {"Density", "Pressure", "Velocities", "InternalEnergy"};
  const std::string length = " [" + s.units.label(pos.info.dim) + "]";
  for (int q = 0; q < 4; ++q) {
    panels[q].title = titles[q];
    panels[q].x_label = "x" + length;
    const io::Dataset* d = s.gas.find(names[q]);
    panels[q].y_label = symbols[q];
    if (!d) continue;  // e.g. no pressure in an isothermal run: an empty panel
    panels[q].y_label += " [" + s.units.label(d->info.dim) + "]";
    panels[q].x = x;
    panels[q].y.resize(n);
    for (std::size_t i = 0; i < n; ++i) panels[q].y[i] = d->values[i * d->components];
  }
  need(s, "Density");
  if (ex)
    add_exact_lines(*ex, *std::min_element(x.begin(), x.end()),
                    *std::max_element(x.begin(), x.end()), s.time, panels);
  return panels;
}

}  // namespace orbita::maps
