// Physics image regression: maps made the way `orbita render` makes them (orbita::maps: the
// column projection, the slice of a run through maps::gas_map on the run's own view) compared
// pixel by pixel with maps of the analytic solution on the same pixels, not with earlier renders
// of the code. Each comparison has a stated tolerance and a negative control (the analytic map
// of a slightly different problem) that must fail it. When a comparison fails, the image pair
// and their difference are written to ORBITA_BINARY_DIR/render_test_out/physics/.
//
//   single particle: the column density of one SPH particle against the line-of-sight integral
//                    of the cubic spline, written out and integrated here (not the kernel
//                    module's tables), averaged over each pixel;
//   Sod tube:        a 3D Sod run (scenes/sod.toml, fewer particles) at t = 0.2, its density
//                    slice against the exact Riemann solution, both through one colour scale
//                    and colour map into pictures;
//   Sedov blast:     a 3D Sedov run (scenes/sedov.toml, 16^3 particles), its density slice
//                    through the centre against the Sedov-Taylor solution, the same way.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "orbita/analysis/riemann.hpp"
#include "orbita/analysis/sedov.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/column.hpp"
#include "orbita/maps/gas_map.hpp"
#include "orbita/maps/rgb_image.hpp"
#include "orbita/maps/run_scan.hpp"
#include "orbita/maps/scene_parameter.hpp"
#include "orbita/maps/shock_tube.hpp"
#include "orbita/render/image.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;
using maps::Map2D;
using maps::RgbImage;

const fs::path kOut = fs::path(ORBITA_BINARY_DIR) / "render_test_out" / "physics";

// Writes NAME_sph.png, NAME_analytic.png and NAME_difference.png (the largest channel
// difference, amplified 4x) for a failed comparison.
void keep_pair(const std::string& name, const RgbImage& sph, const RgbImage& analytic) {
  fs::create_directories(kOut);
  write_png(kOut / (name + "_sph.png"), sph);
  write_png(kOut / (name + "_analytic.png"), analytic);
  write_png(kOut / (name + "_difference.png"), maps::difference_image(sph, analytic, 4.0));
  std::printf("%s: images written to %s\n", name.c_str(), kOut.c_str());
}

// Removes what keep_pair wrote for NAME in an earlier, failed run of the test.
void drop_pair(const std::string& name) {
  for (const char* part : {"_sph.png", "_analytic.png", "_difference.png"})
    fs::remove(kOut / (name + part));
}

// A map on the pixels of `like`, with value f(x, y) at each pixel centre.
Map2D map_like(const Map2D& like, const std::function<double(double, double)>& f) {
  Map2D m = like;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      m.at(i, j) = f(m.x0 + (i + 0.5) * m.dx(), m.y0 + (j + 0.5) * m.dy());
  return m;
}

// ---------------------------------------------------------------------------------------------
// Single particle.

// The 3D kernels with h = 1, written out here: the cubic spline M4 (Monaghan 1992) and, for the
// negative control, Wendland C2 with the same support 2 h (Dehnen & Aly 2012).
double cubic_w(double q) {
  if (q < 1) return (1 - 1.5 * q * q + 0.75 * q * q * q) / M_PI;
  if (q < 2) return 0.25 * (2 - q) * (2 - q) * (2 - q) / M_PI;
  return 0.0;
}
double wendland_c2_w(double q) {
  if (q >= 2) return 0.0;
  const double a = 1 - 0.5 * q;
  return 21.0 / (16.0 * M_PI) * a * a * a * a * (1 + 2 * q);
}

// Y(s) = int W(sqrt(s^2 + z^2)) dz over the line of sight at projected distance s (h = 1), by
// composite Simpson rules on [0, z1] and [z1, zmax], split where q = 1 (the spline's pieces
// meet), tabulated on 4001 points of s in [0, 2] and interpolated linearly (error ~ds^2/8 Y'' ~
// 1e-8 of Y(0)).
class LineOfSight {
 public:
  explicit LineOfSight(double (*w)(double)) : y_(kNodes) {
    auto simpson = [w](double s, double a, double b) {
      constexpr int n = 400;
      const double dz = (b - a) / n;
      double sum = 0;
      for (int k = 0; k <= n; ++k)
        sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * w(std::hypot(s, a + k * dz));
      return sum * dz / 3;
    };
    for (int k = 0; k < kNodes; ++k) {
      const double s = 2.0 * k / (kNodes - 1);
      const double zmax = std::sqrt(std::max(0.0, 4 - s * s));
      const double z1 = std::sqrt(std::max(0.0, 1 - s * s));
      y_[k] = 2 * (simpson(s, 0, z1) + simpson(s, z1, zmax));
    }
  }
  double operator()(double s) const {
    if (s >= 2) return 0.0;
    const double x = s / 2 * (kNodes - 1);
    const int k = std::min(int(x), kNodes - 2);
    return y_[k] + (x - k) * (y_[k + 1] - y_[k]);
  }

 private:
  static constexpr int kNodes = 4001;
  std::vector<double> y_;
};

// The analytic column density m / h^2 Y(|r - r0| / h) averaged over each pixel of `like` (3 x 3
// sub-cells with 3 x 3 Gauss points each).
Map2D analytic_column(const Map2D& like, const LineOfSight& Y, double m, double h, double x0,
                      double y0) {
  const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  Map2D out = like;
  const double dx = like.dx(), dy = like.dy();
  for (int j = 0; j < out.ny; ++j)
    for (int i = 0; i < out.nx; ++i) {
      const double px = like.x0 + i * dx, py = like.y0 + j * dy;
      // Pixels beyond the support: 0.
      const double cx = std::clamp(x0, px, px + dx), cy = std::clamp(y0, py, py + dy);
      if (std::hypot(cx - x0, cy - y0) >= 2 * h) {
        out.at(i, j) = 0;
        continue;
      }
      double sum = 0;
      for (int sa = 0; sa < 3; ++sa)
        for (int sb = 0; sb < 3; ++sb)
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
              const double x = px + (sa + 0.5 + 0.5 * g[a]) / 3 * dx;
              const double y = py + (sb + 0.5 + 0.5 * g[b]) / 3 * dy;
              sum += gw[a] * gw[b] / 36 * Y(std::hypot(x - x0, y - y0) / h);
            }
      out.at(i, j) = m / (h * h) * sum;
    }
  return out;
}

struct ColumnError {
  double max_rel = 0;   // largest |map - ref| / ref where ref > 1e-2 of the peak
  double max_peak = 0;  // largest |map - ref| over all pixels, relative to the peak
};

ColumnError column_error(const Map2D& map, const Map2D& ref) {
  double peak = 0;
  for (double v : ref.v) peak = std::max(peak, v);
  ColumnError e;
  for (std::size_t k = 0; k < ref.v.size(); ++k) {
    const double d = std::abs(map.v[k] - ref.v[k]);
    e.max_peak = std::max(e.max_peak, d / peak);
    if (ref.v[k] > 1e-2 * peak) e.max_rel = std::max(e.max_rel, d / ref.v[k]);
  }
  return e;
}

// One particle of mass 2 off the pixel grid's symmetry at (0.013, -0.021) on 128^2 pixels of
// [-1, 1]^2 with h = 0.3, 0.09, 0.0625 and 0.03 (19, 6, 4 and 2 pixels): the branches of the exact
// pixel-average deposit (corrected midpoint, 2 x 2 Gauss, exact edge integrals of the projected
// kernel) with ColumnMethod::direct, and the renderer's default ColumnMethod::pyramid (what
// `orbita render` draws; it moves particles above 8 pixels to a coarser level).
//   direct:  max |map - analytic| / analytic over the pixels where the analytic value exceeds
//            1e-2 of the peak, tolerance 1e-3; measured 1.5e-6, 1.9e-4, 3.5e-4, 2.1e-5. (In the
//            outer 1 % of the kernel, where Y ~ (2 - q)^4 changes fast across a pixel, the
//            relative error grows to 3.3e-3 at 4 px; it is below 5e-5 of the peak there.)
//   pyramid: max |map - analytic| / peak over all pixels, tolerance 1e-3 (the accuracy
//            column.hpp states for it); measured 5.8e-4 at 19 px (the relative error above 1e-2
//            of the peak reaches 6.7e-3 there), as direct for the others (<= 4.3e-5).
// Negative controls: the analytic maps of the same particle with h 5 % larger (peak 9 % lower)
// and of the Wendland C2 kernel must miss both tolerances by more than 10 times (measured: 0.40
// relative and 0.09 of the peak at least).
TEST(PhysicsImages, SingleParticleColumnIsTheProjectedKernel) {
  const LineOfSight cubic(cubic_w), wendland(wendland_c2_w);
  const maps::ProjectedKernel kernel(kernels::KernelKind::cubic);
  constexpr double kTolDirect = 1e-3, kTolPyramid = 1e-3;
  const double m = 2.0, x0 = 0.013, y0 = -0.021;
  for (double h : {0.3, 0.09, 0.0625, 0.03}) {
    maps::SphSample p;
    p.u = {x0}, p.v = {y0}, p.w = {0}, p.m = {m}, p.h = {h};
    maps::PlaneSpec plane;
    plane.nx = plane.ny = 128;
    const Map2D direct = maps::column_map(p, plane, kernel, maps::ColumnMethod::direct);
    const Map2D pyramid = maps::column_map(p, plane, kernel);
    const Map2D ref = analytic_column(direct, cubic, m, h, x0, y0);
    const Map2D wider = analytic_column(direct, cubic, m, 1.05 * h, x0, y0);
    const Map2D other = analytic_column(direct, wendland, m, h, x0, y0);
    const ColumnError d = column_error(direct, ref), py = column_error(pyramid, ref);
    const ColumnError d_wider = column_error(direct, wider), d_other = column_error(direct, other);
    const ColumnError p_wider = column_error(pyramid, wider);
    const ColumnError p_other = column_error(pyramid, other);
    std::printf(
        "single particle h = %.2f (%.0f px): direct max rel error %.2e (1.05 h: %.2e, Wendland "
        "C2: %.2e); pyramid max error / peak %.2e (1.05 h: %.2e, Wendland C2: %.2e; max rel "
        "%.2e)\n",
        h, h / direct.dx(), d.max_rel, d_wider.max_rel, d_other.max_rel, py.max_peak,
        p_wider.max_peak, p_other.max_peak, py.max_rel);
    EXPECT_LT(d.max_rel, kTolDirect) << "h = " << h;
    EXPECT_LT(py.max_peak, kTolPyramid) << "h = " << h;
    for (const ColumnError& e : {d_wider, d_other}) EXPECT_GT(e.max_rel, 10 * kTolDirect);
    for (const ColumnError& e : {p_wider, p_other}) EXPECT_GT(e.max_peak, 10 * kTolPyramid);
    char name[64];
    std::snprintf(name, sizeof name, "single_particle_h%.2f", h);
    drop_pair(std::string(name) + "_direct");
    drop_pair(std::string(name) + "_pyramid");
    if (!(d.max_rel < kTolDirect) || !(py.max_peak < kTolPyramid)) {
      const maps::ColourScale scale = maps::auto_scale(ref.v, true);
      const bool pyr = !(py.max_peak < kTolPyramid);
      keep_pair(std::string(name) + (pyr ? "_pyramid" : "_direct"),
                maps::colourise(pyr ? pyramid : direct, scale, maps::ColourMap::viridis),
                maps::colourise(ref, scale, maps::ColourMap::viridis));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Runs of the scenes, with fewer particles.

struct SceneRun {
  io::Snapshot last;  // the snapshot at t_end
  maps::RunScan scan;
  double seconds = 0;
};

// Runs scenes/SCENE.toml with `overrides` (snapshots at 0 and t_end only) into kOut/NAME, and
// scans it as `orbita render` does (slice axis z).
SceneRun run_scene(const std::string& name, const std::string& scene,
                   std::vector<std::string> overrides, double t_end) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir = kOut / name;
  fs::remove_all(dir);
  // Formatted whole (string concatenation here trips a gcc 12 -Warray-bounds false positive).
  char t_key[64], every_key[80];
  std::snprintf(t_key, sizeof t_key, "run.t_end=%.17g", t_end);
  std::snprintf(every_key, sizeof every_key, "output.snapshot_every=%.17g", t_end);
  overrides.emplace_back(t_key);
  overrides.emplace_back(every_key);
  overrides.emplace_back("output.checkpoint=false");
  sim::Scene sc =
      sim::load_scene(fs::path(ORBITA_SOURCE_DIR) / "scenes" / (scene + ".toml"), overrides);
  sim::RunControl control;
  control.out_override = dir;
  std::FILE* null = std::fopen("/dev/null", "w");
  control.log = null;
  sim::run(sc, control);
  std::fclose(null);
  const std::vector<fs::path> snapshots = io::list_snapshots(dir);
  SceneRun r;
  r.scan = maps::scan_run(snapshots, io::Timeseries{}, maps::Axis::z);
  r.last = io::read_snapshot(snapshots.back());
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// The density slice of the run's last snapshot through the scan's depth w0 (the gas centre of
// mass), on the run's view at `resolution`, as `orbita render --mode slice` draws it, cut to the
// pixels inside the periodic box.
Map2D density_slice(const SceneRun& r, int resolution) {
  maps::MapOptions o;
  o.mode = maps::Mode::slice;
  o.resolution = resolution;
  const maps::ProjectedKernel kernel(r.scan.kernel);
  const Map2D full = maps::gas_map(r.last, o, r.scan, kernel).map;
  const maps::PeriodicBox& b = *r.scan.box;
  int i0 = full.nx, i1 = -1, j0 = full.ny, j1 = -1;
  for (int j = 0; j < full.ny; ++j)
    for (int i = 0; i < full.nx; ++i) {
      const double x = full.x0 + (i + 0.5) * full.dx(), y = full.y0 + (j + 0.5) * full.dy();
      if (x < b.lo[0] || x > b.hi[0] || y < b.lo[1] || y > b.hi[1]) continue;
      i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
    }
  Map2D m{i1 - i0 + 1,
          j1 - j0 + 1,
          full.x0 + i0 * full.dx(),
          full.x0 + (i1 + 1) * full.dx(),
          full.y0 + j0 * full.dy(),
          full.y0 + (j1 + 1) * full.dy(),
          {}};
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) m.v.push_back(full.at(i, j));
  return m;
}

// Both maps through one colour scale (linear, the analytic map's range) and colour map
// (viridis) into pictures, and their difference.
struct Compared {
  RgbImage sph, analytic;
  maps::ImageDifference d;
};
Compared compare(const Map2D& sph, const Map2D& analytic) {
  const maps::ColourScale scale = maps::auto_scale(analytic.v, false);
  Compared c{maps::colourise(sph, scale, maps::ColourMap::viridis),
             maps::colourise(analytic, scale, maps::ColourMap::viridis),
             {}};
  c.d = maps::image_difference(c.sph, c.analytic, 0.1);
  return c;
}

// Tolerances of a comparison: the fraction of pixels off by more than 0.1 (`over`) and, when
// below 1, the mean difference.
struct Tolerance {
  double over, mean = 1.0;
};

// The comparison passes both tolerances or, for a negative control, fails every one given;
// otherwise the pair is written for a look.
void expect_match(const std::string& name, const Compared& c, const Tolerance& tol) {
  EXPECT_LT(c.d.fraction_over, tol.over) << name;
  EXPECT_LT(c.d.mean, tol.mean) << name;
  if (!(c.d.fraction_over < tol.over && c.d.mean < tol.mean))
    keep_pair(name, c.sph, c.analytic);
  else
    drop_pair(name);
}
void expect_mismatch(const std::string& name, const Compared& c, const Tolerance& tol) {
  const bool fails = c.d.fraction_over > tol.over && (tol.mean >= 1 || c.d.mean > tol.mean);
  EXPECT_TRUE(fails) << name << ": the negative control passes a tolerance (" << c.d.fraction_over
                     << " of the pixels off by > 0.1, mean " << c.d.mean << ")";
  if (!fails)
    keep_pair(name, c.sph, c.analytic);
  else
    drop_pair(name);
}

// Image metrics of both physics tests: the fraction of pixels whose largest channel differs by
// more than 0.1 of the range (`over`: 25 levels, about a tenth of the colour scale in viridis),
// sensitive to where the waves are, and the mean over pixels and channels of |RGB_sph -
// RGB_analytic| / 255 (`mean`), sensitive to amplitudes too.
void report(const char* what, const maps::ImageDifference& d) {
  std::printf("%s: mean |dRGB| / 255 = %.4f, max %.3f, %.3f of the pixels off by > 0.1\n", what,
              d.mean, d.max, d.fraction_over);
}

// ---------------------------------------------------------------------------------------------
// Sod tube.

// scenes/sod.toml with setup.n_particles = 4000 (the nearest lattice pair: 3376 particles,
// h_left ~ 1.4 times the standard run's) to t = 0.2, sliced through the tube's middle plane
// (z = w/2, the scan's depth) on the run's 2.2-wide view at 512 pixels: 432 x 20 pixels inside
// the tube. The exact map is the periodic tube's exact Riemann solution (maps::tube_exact:
// interface at x = 0 and its mirror at x = +-1) at each pixel centre. Both go through the linear
// colour scale of the exact map's range (0.125..1) and viridis. Measured: 3.6 % of the pixels
// off by more than 0.1, those of the shock and contact (smeared over ~3 h) and of the
// rarefaction's ends; mean difference 0.0099 (the standard run's binned L1 of 0.008 is 0.009 of
// the colour range). Tolerances 6 % and 0.015. Negative controls: the exact solution at t = 0.12
// (shock at x = 0.22 instead of 0.37; measured 40 %, 0.068) and with gamma = 1.4 (8.7 %, 0.022)
// must exceed both.
TEST(PhysicsImages, SodTubeSliceIsTheExactRiemannSolution) {
  const SceneRun r = run_scene("sod", "sod", {"setup.n_particles=4000"}, 0.2);
  ASSERT_NEAR(r.last.time, 0.2, 1e-12);
  const Map2D sph = density_slice(r, 512);
  std::printf("Sod: %zu particles, run %.1f s, slice %d x %d pixels inside the tube\n",
              r.last.gas.count, r.seconds, sph.nx, sph.ny);
  const analysis::ExactRiemann ex = *maps::shock_tube_exact(r.last);
  auto exact_map = [&](const analysis::ExactRiemann& e, double t) {
    const analysis::Primitive L = e.sample(-1e300), R = e.sample(1e300);
    const analysis::ExactRiemann mirror(R, L, e.gamma());
    return map_like(sph, [&](double x, double) { return maps::tube_exact(e, mirror, x, t).rho; });
  };
  const Tolerance kTol{0.06, 0.015};
  const Compared c = compare(sph, exact_map(ex, r.last.time));
  report("Sod t = 0.2", c.d);
  const Compared early = compare(sph, exact_map(ex, 0.12));
  report("Sod negative control, exact at t = 0.12", early.d);
  const analysis::ExactRiemann soft({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  const Compared gamma = compare(sph, exact_map(soft, r.last.time));
  report("Sod negative control, exact with gamma = 1.4", gamma.d);
  expect_match("sod", c, kTol);
  expect_mismatch("sod_t0.12", early, kTol);
  expect_mismatch("sod_gamma1.4", gamma, kTol);
}

// ---------------------------------------------------------------------------------------------
// Sedov blast.

// scenes/sedov.toml with 16^3 particles (h ~ 0.075 in the ambient gas) to t = 0.08, when the
// shock is at R = 0.42, sliced through the centre (z = 0) on the box face, 128^2 pixels. The
// analytic map is SedovTaylor (the scene's E, rho0, gamma) at r = |(x, y, 0)|; both through the
// linear colour scale of the analytic map's range (0..4) and viridis. SPH cannot follow the thin
// shell of the solution at this resolution: its density peak is about half the jump of 4,
// spread over ~2-3 h on both sides of R, and the evacuated centre keeps ~0.1-0.2 of rho0 where
// the solution goes to 0. Measured: 16 % of the pixels off by more than 0.1, about the same at
// 20^3 and 24^3 (17 %; the thin peak stays unresolved). Tolerance 22 %. Negative control: the
// analytic map at 0.7 t (shock at 0.87 R, 0.055 inwards; measured 28.5 %) must exceed it. The
// mean difference (0.041, 0.050 for the control) tells them apart too little to be a criterion.
TEST(PhysicsImages, SedovSliceIsTheSedovTaylorSolution) {
  const double t_end = 0.08;
  const SceneRun r = run_scene("sedov", "sedov", {"setup.n_particles=4096"}, t_end);
  ASSERT_NEAR(r.last.time, t_end, 1e-12);
  const Map2D sph = density_slice(r, 128);
  std::printf("Sedov: %zu particles, run %.1f s, slice %d x %d pixels\n", r.last.gas.count,
              r.seconds, sph.nx, sph.ny);
  const analysis::SedovTaylor st(maps::number_parameter(r.last, "eos.gamma"), 3,
                                 maps::number_parameter(r.last, "setup.energy"),
                                 maps::number_parameter(r.last, "setup.rho"));
  const double w0 = r.scan.w0;
  auto analytic = [&](double t) {
    return map_like(sph, [&](double x, double y) {
      return st.sample(std::sqrt(x * x + y * y + w0 * w0), t).rho;
    });
  };
  const Tolerance kTol{0.22};
  const Compared c = compare(sph, analytic(t_end));
  report("Sedov", c.d);
  const Compared early = compare(sph, analytic(0.7 * t_end));
  report("Sedov negative control, analytic at 0.7 t", early.d);
  expect_match("sedov", c, kTol);
  expect_mismatch("sedov_0.7t", early, kTol);
}

}  // namespace
}  // namespace orbita::render
