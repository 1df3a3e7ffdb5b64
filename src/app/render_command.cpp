// `orbita render RUN_DIR [options]`: options parsed here, work done by the render module.
#include "render_command.hpp"

#include <fmt/format.h>

#include "orbita/core/errors.hpp"
#include "orbita/galaxy/rotation_curve.hpp"

#ifdef ORBITA_HAVE_RENDER
#include "orbita/maps/field_names.hpp"
#include "orbita/maps/options.hpp"
#include "orbita/render/options.hpp"
#include "orbita/render/render_run.hpp"
#endif

namespace orbita::app {

void add_render_options(CLI::App& cmd, RenderArgs& a) {
  cmd.add_option("run_dir", a.run_dir, "Run directory written by `orbita run`")->required();
  cmd.add_option("--field", a.field,
                 "Gas field to map, any case: Density (rho), Pressure (P), InternalEnergy (u), "
                 "SmoothingLength (h), Velocities.x|y|z|norm (vx, v.norm), Masses (m), ...");
  cmd.add_option("--mode", a.mode, "slice | column | grid | 3d | volume | profile");
  cmd.add_option("--axis", a.axis, "Line of sight: x | y | z");
  cmd.add_option("--resolution", a.resolution, "Pixels along the longer image side");
  cmd.add_option("--range", a.range, "Fixed colour range lo:hi (code units)");
  cmd.add_flag("--log", a.log, "Logarithmic colour scale (the default for density)");
  cmd.add_flag("--linear", a.linear,
               "Linear colour scale (the default for fields other than density)")
      ->excludes("--log");
  cmd.add_option("--cmap", a.cmap, "viridis | inferno | magma | diverging | nebula | stellar");
  cmd.add_flag("--movie", a.movie, "Also encode render/movie.mp4 with ffmpeg");
  cmd.add_flag("--vtk,!--no-vtk", a.vtk,
               "Write .vtu/.pvd/.vtp/.vti files for ParaView (default on)");
  cmd.add_flag("--map-data,!--no-map-data", a.map_data,
               "Slice and column maps: also write their values as render/maps/*.h5 (and .vti "
               "with --vtk) (default on)");
  cmd.add_flag("--shepard", a.shepard, "Shepard-normalised interpolation for fields");
  cmd.add_option("--weight", a.weight,
                 "Column mode: mass (default: column density, mass-weighted fields) | density "
                 "(density-weighted: dense gas dominates)");
  cmd.add_option("--grid-side", a.grid_side,
                 "3D grid cells along the image side (grid, volume; default min(resolution, 256) "
                 "for grid, 128 for volume)");
  cmd.add_option("--orbit", a.orbit,
                 "3D views: degrees the camera turns around the gas over the run (default 360)");
  cmd.add_option("--elevation", a.elevation,
                 "3D views: camera elevation above the image plane in degrees (default 25)");
}

int render_command(const RenderArgs& a) {
#ifdef ORBITA_HAVE_RENDER
  render::RenderOptions o;
  if (!a.field.empty()) o.field = a.field;
  if (!a.mode.empty()) o.mode = maps::parse_mode(a.mode);
  if (!a.axis.empty()) o.axis = maps::parse_axis(a.axis);
  if (a.resolution > 0) o.resolution = a.resolution;
  if (!a.range.empty()) o.range = render::parse_range(a.range);
  // Densities span decades (collapse cores, disc gaps): log scale unless asked otherwise, as in
  // SPLASH.
  o.log = a.log || (!a.linear && maps::canonical_field(o.field) == "Density");
  if (!a.cmap.empty()) o.cmap = maps::parse_colour_map(a.cmap);
  o.movie = a.movie;
  o.vtk = a.vtk;
  o.map_data = a.map_data;
  o.shepard = a.shepard;
  if (!a.weight.empty()) o.weight = maps::parse_weight(a.weight);
  o.grid_side = a.grid_side;
  o.camera_orbit_deg = a.orbit;
  o.camera_elevation_deg = a.elevation;
  // Galaxy runs: the analytic rotation curves of the scene's components (orbita::galaxy),
  // drawn dashed beside the measured ones.
  o.analytic_rotation = [](const std::string& scene, const std::vector<double>& R) {
    std::vector<maps::AnalyticCurve> out;
    for (auto& c : galaxy::analytic_rotation_curve(scene, R))
      out.push_back({std::move(c.name), std::move(c.v)});
    return out;
  };
  render::validate(o);
  const render::RenderSummary summary = render::render_run(a.run_dir, o);
  // Every readable snapshot was rendered; the damaged ones were named as they were found.
  if (const std::string damage = render::damage_summary(summary); !damage.empty())
    throw InputError("render: " + damage);
  return 0;
#else
  throw InputError("this orbita was built without the render module (ORBITA_WITH_RENDER=OFF)");
#endif
}

}  // namespace orbita::app
