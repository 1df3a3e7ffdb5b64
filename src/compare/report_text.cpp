#include "orbita/compare/report_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace orbita::compare {

std::string sci(double v) {
  if (std::isnan(v)) return "—";
  return fmt::format("{:.2e}", v);
}

std::string row_status(const Row& r) {
  if (!r.variant.skipped.empty()) return "skipped";
  if (!r.run.ok) return "failed";
  if (!r.measures) return "unreadable";
  return r.run.stopped ? "stopped (time limit)" : "ok";
}

namespace {

std::string analytic_heading(const Report& r) {
  for (const Row& row : r.rows)
    if (row.measures) {
      switch (row.measures->solution) {
        case Solution::kepler:
          return "Kepler |dr|/|r0|";
        case Solution::none:
          return "";
        default:
          return "L1(rho)";
      }
    }
  return "";
}

}  // namespace

std::vector<std::string> table_header(const Report& r) {
  std::vector<std::string> h = {"Variant",       "Status",         "max |dE/E0|",
                                "final |dE/E0|", "momentum error", "ang. momentum error"};
  if (const auto a = analytic_heading(r); !a.empty()) h.push_back(a);
  h.insert(h.end(), {"t (last snapshot)", "steps", "wall [s]"});
  return h;
}

std::vector<std::string> table_cells(const Report& r, const Row& row) {
  const bool analytic = !analytic_heading(r).empty();
  std::vector<std::string> c = {row.variant.base ? "base (the scene as written)" : row.variant.name,
                                row_status(row)};
  if (!row.measures) {
    c.insert(c.end(), {"—", "—", "—", "—"});
    if (analytic) c.push_back("—");
    c.insert(
        c.end(),
        {"—", "—", row.run.wall_seconds > 0 ? fmt::format("{:.2f}", row.run.wall_seconds) : "—"});
    return c;
  }
  const Measures& m = *row.measures;
  c.insert(c.end(), {sci(m.energy_max), sci(m.energy_final), sci(m.momentum),
                     sci(m.angular_momentum) + (m.periodic ? " (periodic: not conserved)" : "")});
  if (analytic) c.push_back(m.solution != Solution::none ? sci(m.analytic_error) : "—");
  c.insert(c.end(), {fmt::format("{:.6g}", m.t_final), fmt::format("{}", m.steps),
                     fmt::format("{:.2f}", row.run.wall_seconds)});
  return c;
}

std::vector<std::string> definitions(const Report& r) {
  std::vector<std::string> d = {
      "Energy error: |E(t) - E(0)| / |E(0)| over the rows of timeseries.h5 (/diagnostics, E = "
      "kinetic + potential + thermal), its maximum and its last value.",
      "Momentum error: max_t |P(t) - P(0)| / max_t sqrt(2 M E_kin(t)), the change of total "
      "momentum in units of the total mass times the mass-weighted rms speed (a bound of "
      "sum m |v|; a scale also when P(0) = 0).",
      "Angular momentum error: max_t |L(t) - L(0)| / |L(0)|, or, when |L(0)| is below 1e-8 of "
      "max_t sqrt(2 M E_kin) R_rms(0) (R_rms: mass-weighted rms distance from the origin at t = "
      "0), divided by that scale. In a periodic box angular momentum is not conserved.",
      "Steps and t: of the run's last snapshot.",
      fmt::format("Wall time: of the variant's `orbita run` process, scene setup and output "
                  "included; {} run{} at a time with {} thread{} each, so runs that shared the "
                  "machine with others are slower than alone (compare_run.toml in each run "
                  "directory has the figures).",
                  r.at_once, r.at_once == 1 ? "" : "s", r.threads_each,
                  r.threads_each == 1 ? "" : "s"),
  };
  for (const Row& row : r.rows)
    if (row.measures && row.measures->solution != Solution::none) {
      const Measures& m = *row.measures;
      if (m.solution == Solution::kepler)
        d.push_back(fmt::format(
            "Kepler error: {} at the last snapshot (t = {:.6g}), against the two-body orbit "
            "propagated from the first snapshot (analysis/kepler.hpp).",
            m.analytic_over, m.t_final));
      else
        d.push_back(fmt::format(
            "L1(rho): mean over {} of |rho_i - rho_exact(q_i, t)| at the last snapshot (t = "
            "{:.6g}; q = x for the tube and the toy star, r for Sedov), against the {}.",
            m.analytic_over, m.t_final, solution_name(m.solution)));
      break;
    }
  if (!r.solution_note.empty()) d.push_back(r.solution_note);
  return d;
}

std::vector<KeySlide> compared_slides(const Report& r) {
  std::vector<std::string> keys = r.varied_keys;
  for (const Row& row : r.rows) keys.push_back(row.variant.key);
  std::vector<KeySlide> out;
  for (const std::string& k : keys) {
    if (k.empty()) continue;
    bool seen = false;
    for (const auto& o : out) seen = seen || o.key == k;
    if (seen) continue;
    if (const LectureSlide* s = lecture_slide(k)) out.push_back({k, s});
  }
  return out;
}

std::string run_directories_note(const Report& r) {
  std::string first;
  for (const Row& row : r.rows)
    if (row.run.ok) {
      first = row.variant.name;
      break;
    }
  return "Every variant's directory is an ordinary `orbita run` directory (snapshots, "
         "timeseries.h5, run.log, and compare_run.toml with the wall time and overrides): every "
         "`orbita render` option works on it, e.g. `orbita render " +
         (first.empty() ? std::string("DIR/<variant>") : "<this directory>/" + first) + "`.";
}

}  // namespace orbita::compare
