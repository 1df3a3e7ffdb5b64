#include "orbita/compare/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "orbita/compare/defaults.hpp"
#include "orbita/compare/plots.hpp"
#include "orbita/compare/profiles.hpp"
#include "orbita/compare/report.hpp"
#include "orbita/compare/runner.hpp"
#include "orbita/compare/sentences.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::compare {

namespace {

// The first line of an error message (a ConfigErrors lists one problem per line after a count).
std::string brief(const std::string& what) {
  std::string s = what;
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

// A run directory from an earlier compare is replaced; any other directory is left alone.
void clear_run_dir(const std::filesystem::path& d) {
  std::error_code ec;
  if (!std::filesystem::exists(d, ec)) return;
  if (!std::filesystem::exists(d / "compare_run.toml", ec) && !std::filesystem::is_empty(d, ec))
    throw FileError("compare: " + d.string() +
                    " exists and was not written by orbita compare; choose another --out");
  std::filesystem::remove_all(d, ec);
  if (ec) throw FileError("compare: cannot clear " + d.string() + ": " + ec.message());
}

std::string solution_note(SceneKind kind, const std::string& setup, bool any_solution) {
  if (any_solution) return {};
  if (setup == "\"evrard\"")
    return "Evrard's collapse has no analytic solution: no L1 column (the published profiles of "
           "Evrard 1988 and later papers are not bundled with Orbita).";
  return kind == SceneKind::gas ? "This scene has no analytic solution in Orbita: no L1 column."
                                : "No analytic orbit: the Kepler error needs exactly two bodies.";
}

}  // namespace

CompareResult run_compare(const CompareOptions& o) {
  // 1. The base scene and every variant, validated before anything runs.
  std::string base_setup;
  Resolved resolved;
  std::filesystem::path scene_out;
  {
    sim::Scene base = sim::load_scene(o.scene, o.sets);
    resolved = base.config.resolved_flat();
    base_setup = plain_value(resolved, "setup.type");
    scene_out = base.output.dir;
  }
  const SceneKind kind = scene_kind(resolved);
  std::vector<Variant> variants;
  std::vector<std::string> varied_keys;
  if (o.vary.empty()) {
    variants = default_variants(kind, resolved);
  } else {
    std::vector<Axis> axes;
    for (const auto& v : o.vary) axes.push_back(parse_vary(v));
    for (const auto& a : axes) varied_keys.push_back(a.key);
    variants = o.zip ? listed(axes) : product(axes);
  }
  std::vector<std::string> problems;
  for (Variant& v : variants) {
    if (v.base) continue;
    try {
      sim::load_scene(o.scene, overrides(v, o.sets));
    } catch (const InputError& e) {
      if (!o.vary.empty())
        problems.push_back("variant " + v.name + ": " + e.what());
      else
        v.skipped = brief(e.what());
    }
  }
  if (!problems.empty()) {
    std::string msg = fmt::format(
        "compare: {} of {} variants refused by the scene:", problems.size(), variants.size());
    for (const auto& p : problems) msg += "\n" + p;
    throw InputError(msg);
  }
  {
    std::vector<std::string> names;
    for (const auto& v : variants) {
      for (const auto& n : names)
        if (n == v.name) throw InputError("compare: two variants share the directory " + n);
      names.push_back(v.name);
    }
  }

  // 2. The runs.
  CompareResult result;
  result.dir = o.out.empty() ? std::filesystem::path(scene_out.string() + "_compare") : o.out;
  std::vector<RunRequest> requests;
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (!variants[i].skipped.empty()) continue;
    clear_run_dir(result.dir / variants[i].name);
    requests.push_back({variants[i].name, overrides(variants[i], o.sets)});
    which.push_back(i);
  }
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  Parallelism par = plan(static_cast<int>(requests.size()), o.threads, cores);
  par.timeout = o.timeout;
  par.relative_timeout = o.relative_timeout;
  if (o.log)
    fmt::print(o.log, "orbita compare: {} variants of {}, {} at a time, {} threads each -> {}\n",
               requests.size(), o.scene.string(), par.at_once, par.threads_each,
               result.dir.string());
  const std::vector<RunOutcome> outcomes =
      run_all(o.exe, o.scene, requests, result.dir, par, o.log);

  // 3. Measures, figures and the report.
  Report rep;
  rep.scene = o.scene.string();
  rep.title = "orbita compare: " + o.scene.stem().string();
  rep.command = o.command;
  rep.kind = kind == SceneKind::gas ? "gas" : "N-body";
  rep.defaults = o.vary.empty();
  rep.varied_keys = varied_keys;
  rep.at_once = par.at_once;
  rep.threads_each = par.threads_each;
  for (Variant& v : variants) {
    Row row;
    row.variant = v;
    rep.rows.push_back(std::move(row));
  }
  for (std::size_t k = 0; k < requests.size(); ++k) {
    Row& row = rep.rows[which[k]];
    row.run = outcomes[k];
    if (!row.run.ok) {
      row.problem = "the run failed (exit code " + std::to_string(row.run.exit_code) +
                    "): " + row.run.message;
      ++result.failed;
      continue;
    }
    try {
      row.measures = measure_run(result.dir / row.variant.name);
    } catch (const Error& e) {
      row.problem = std::string("its output could not be measured: ") + e.what();
      ++result.failed;
    }
  }
  write_sentences(rep.rows);
  bool any_solution = false;
  double t_last = 0;
  for (const Row& row : rep.rows)
    if (row.measures) t_last = std::max(t_last, row.measures->t_final);
  // Profiles and maps at one time: the runs that reached the last time (not those stopped early).
  std::vector<PlotRun> plot_runs, map_runs;
  std::vector<ProfileRun> profile_runs;
  for (const Row& row : rep.rows)
    if (row.measures) {
      const std::string label = row.variant.base ? "base" : row.variant.name;
      plot_runs.push_back({label, result.dir / row.variant.name, &*row.measures});
      any_solution = any_solution || row.measures->solution != Solution::none;
      if (std::abs(row.measures->t_final - t_last) <= 1e-9 * std::max(1.0, std::abs(t_last))) {
        map_runs.push_back(plot_runs.back());
        profile_runs.push_back({label, row.measures->last_snapshot});
      } else {
        rep.notes.push_back(fmt::format(
            "{} is not in the profiles and maps: its last snapshot is at t = {:.6g}, the others' "
            "at t = {:.6g}.",
            label, row.measures->t_final, t_last));
      }
    }
  rep.solution_note = solution_note(kind, "\"" + base_setup + "\"", any_solution);
  std::vector<ProfileChart> profiles;
  try {
    profiles = profile_charts(profile_runs);
  } catch (const Error& e) {
    rep.notes.push_back(std::string("No profiles: ") + e.what());
  }
  rep.figures = draw_figures(plot_runs, map_runs, profiles, result.dir, rep.notes);
  write_toml(rep, result.dir / "report.toml");
  write_markdown(rep, result.dir / "report.md");
  write_html(rep, result.dir / "report.html");
  if (o.log)
    fmt::print(o.log, "orbita compare: {} ({} failed)\n", (result.dir / "report.html").string(),
               result.failed);
  return result;
}

}  // namespace orbita::compare
