#include "orbita/compare/measures.hpp"

#include <algorithm>
#include <cmath>

#include "orbita/core/errors.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"

namespace orbita::compare {

namespace {

// sqrt(sum m r^2 / M) about the origin over gas and point masses.
double rms_radius(const io::Snapshot& s) {
  double mr2 = 0, m = 0;
  for (const io::ParticleGroup* g : {&s.gas, &s.points}) {
    const io::Dataset* x = g->find("Coordinates");
    const io::Dataset* ms = g->find("Masses");
    if (!x || !ms) continue;
    for (std::size_t i = 0; i < g->count; ++i) {
      const double* r = x->values.data() + 3 * i;
      mr2 += ms->values[i] * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      m += ms->values[i];
    }
  }
  return m > 0 ? std::sqrt(mr2 / m) : 0.0;
}

}  // namespace

Measures measure_run(const std::filesystem::path& run_dir) {
  Measures out;
  const io::Timeseries ts = io::read_timeseries(run_dir / "timeseries.h5");
  if (ts.rows.empty()) throw FileError("compare: " + run_dir.string() + ": empty time series");
  const auto snaps = io::list_snapshots(run_dir);
  if (snaps.empty()) throw FileError("compare: " + run_dir.string() + ": no snapshot");
  const io::Snapshot first = io::read_snapshot(snaps.front());
  const io::Snapshot last = io::read_snapshot(snaps.back());
  out.last_snapshot = snaps.back();
  out.t_final = last.time;
  out.steps = last.step;
  out.dim = last.domain.dim;
  out.periodic = last.box_size > 0 || last.domain.any_periodic();

  // The time series has no mass column: the total mass of the first snapshot.
  double mass = 0;
  for (const io::ParticleGroup* g : {&first.gas, &first.points})
    if (const io::Dataset* m = g->find("Masses"))
      for (double v : m->values) mass += v;
  const Conserved& c0 = ts.rows.front();
  const double e0 = c0.total();
  double pscale = 0;
  for (const Conserved& c : ts.rows) pscale = std::max(pscale, std::sqrt(2 * mass * c.kinetic));
  const double lscale = pscale * rms_radius(first);
  const double l0 = c0.angular_momentum.norm();
  const bool l_own = l0 > 1e-8 * lscale;
  out.angular_scale = l_own ? "|L(0)|" : "sqrt(2 M E_kin) R_rms";
  for (const Conserved& c : ts.rows) {
    const double de = e0 != 0 ? std::abs(c.total() - e0) / std::abs(e0) : std::abs(c.total());
    out.time.push_back(c.time);
    out.energy_error.push_back(de);
    out.energy_max = std::max(out.energy_max, de);
    if (pscale > 0)
      out.momentum = std::max(out.momentum, (c.momentum - c0.momentum).norm() / pscale);
    const double ls = l_own ? l0 : lscale;
    if (ls > 0)
      out.angular_momentum =
          std::max(out.angular_momentum, (c.angular_momentum - c0.angular_momentum).norm() / ls);
  }
  out.energy_final = out.energy_error.back();

  out.solution = solution_of(last);
  if (out.solution == Solution::kepler) {
    out.analytic_error = kepler_position_error(first, last);
    out.analytic_over = "body 1 about body 0, |r - r_Kepler| / |r(0)|";
  } else if (out.solution != Solution::none) {
    const L1 l1 = density_l1(last);
    out.analytic_error = l1.value;
    out.analytic_over = l1.over;
  }
  return out;
}

}  // namespace orbita::compare
