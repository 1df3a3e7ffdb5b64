// DIR/report.toml: the table of the report, machine-readable, one [[variant]] table per row.
#include <fstream>

#include "orbita/compare/report.hpp"
#include "orbita/compare/toml_text.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::compare {

void write_toml(const Report& r, const std::filesystem::path& path) {
  std::ofstream f(path);
  if (!f) throw FileError("compare: cannot write " + path.string());
  f << "# Written by orbita compare: the table of report.html and report.md.\n";
  f << "scene = " << toml_string(r.scene) << "\nkind = " << toml_string(r.kind)
    << "\ncommand = " << toml_string(r.command) << "\n";
  for (const Row& row : r.rows) {
    f << "\n[[variant]]\nname = " << toml_string(row.variant.name)
      << "\nbase = " << (row.variant.base ? "true" : "false")
      << "\nreference = " << toml_string(row.variant.reference) << "\nstatus = "
      << toml_string(row_status(row) == "stopped (time limit)" ? "stopped" : row_status(row))
      << "\nmessage = "
      << toml_string(!row.variant.skipped.empty() ? row.variant.skipped
                     : row.measures               ? std::string()
                                                  : row.problem)
      << "\nwall_seconds = " << toml_number(row.run.wall_seconds) << "\n";
    f << "values = [";
    for (std::size_t i = 0; i < row.variant.shown.size(); ++i)
      f << (i ? ", " : "")
        << toml_string(row.variant.shown[i].key + "=" + row.variant.shown[i].value);
    f << "]\n";
    if (!row.measures) continue;
    const Measures& m = *row.measures;
    f << "energy_error_max = " << toml_number(m.energy_max)
      << "\nenergy_error_final = " << toml_number(m.energy_final)
      << "\nmomentum_error = " << toml_number(m.momentum)
      << "\nangular_momentum_error = " << toml_number(m.angular_momentum)
      << "\nangular_momentum_scale = " << toml_string(m.angular_scale)
      << "\nsolution = " << toml_string(solution_name(m.solution)) << "\n";
    if (m.solution == Solution::kepler)
      f << "kepler_position_error = " << toml_number(m.analytic_error) << "\n";
    else if (m.solution != Solution::none)
      f << "l1_density = " << toml_number(m.analytic_error)
        << "\nl1_over = " << toml_string(m.analytic_over) << "\n";
    f << "time = " << toml_number(m.t_final) << "\nsteps = " << m.steps << "\n";
  }
  if (!f) throw FileError("compare: cannot write " + path.string());
}

}  // namespace orbita::compare
