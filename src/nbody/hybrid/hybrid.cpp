// Hybrid (TRACE) stepping: flags, the split step, the reversibility check, events.
#include "hybrid.hpp"

#include <algorithm>

#include "collisions.hpp"
#include "encounter_drift.hpp"
#include "ias15/ias15.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::nbody::detail {

Hybrid::Hybrid(const Options& o) : opts_(o) {
  if (!(o.dt > 0.0)) throw ConfigError("[nbody]", "dt", "the hybrid integrator needs dt > 0");
  if (o.corrector != 0)
    throw ConfigError("[nbody]", "corrector",
                      "the hybrid integrator changes its splitting from step to step, where "
                      "symplectic correctors do not apply; use corrector = 0");
}

void Hybrid::init(const PointMasses& bodies, double t0) {
  t0_ = t0;
  steps_ = redone_ = ias_steps_ = 0;
  in_encounter_ = false;
  last_ = {};
  events_.clear();
  ias_dt_ = 0.25 * opts_.dt;
  PointMasses b = bodies;
  for (auto& e : collide_and_eject(b, t0, opts_.G, opts_.ejection_distance)) events_.push_back(e);
  s_.from_bodies(b);
}

bool Hybrid::full_ias15(double t, std::vector<Event>& ev) {
  const double h = opts_.dt;
  Options io = opts_;
  io.integrator = IntegratorKind::ias15;
  io.dt = std::min(ias_dt_, h);
  Ias15 ias(io);
  ias.set_external_force(external_);
  ias.init(s_.to_bodies(opts_.G), 0.0);
  bool changed = false;
  long steps = 0;
  while (ias.time() < h) {
    count_ias15_step(steps, t, h);
    ias.step_toward(h);
    PointMasses now = ias.synchronised();
    auto e = collide_and_eject(now, t + ias.time(), opts_.G, opts_.ejection_distance);
    if (e.empty()) continue;
    changed = true;
    for (auto& x : e) ev.push_back(std::move(x));
    ias.init(now, ias.time());
  }
  ias_dt_ = ias.next_dt();
  s_.from_bodies(ias.synchronised());
  return changed;
}

void Hybrid::apply_merges(const std::vector<DriftMerge>& merges, EncounterFlags& f,
                          std::vector<Event>& ev) {
  FlatSystem& sys = s_.sys;
  std::vector<std::size_t> gone_ext;
  for (const DriftMerge& d : merges) {
    // Mass moves to the survivor, whose (Q, V) already is the mass-weighted mean: sum m_i Q_i and
    // sum m_i V_i, hence the star's inertial state, are unchanged.
    sys.m[d.keep] = d.mass;
    sys.m[d.gone] = 0.0;
    sys.meta.mass[sys.ext[d.keep]] = d.mass;
    sys.meta.radius[sys.ext[d.keep]] = d.radius;
    gone_ext.push_back(sys.ext[d.gone]);
    ev.push_back(d.event);
  }
  std::vector<std::uint64_t> ids(sys.n);  // internal index -> id, to carry the flags over
  for (std::size_t k = 0; k < sys.n; ++k) ids[k] = sys.meta.id[sys.ext[k]];
  PointMasses b = s_.to_bodies(opts_.G);
  std::sort(gone_ext.rbegin(), gone_ext.rend());
  for (std::size_t e : gone_ext) b.remove(e);
  s_.from_bodies(b);
  std::vector<std::size_t> index_of_id;  // new internal index by old internal index
  for (std::size_t k = 0; k < ids.size(); ++k) {
    std::size_t j = 0;
    while (j < s_.sys.n && s_.sys.meta.id[s_.sys.ext[j]] != ids[k]) ++j;
    index_of_id.push_back(j);  // == n: merged away
  }
  EncounterFlags g;
  for (auto [i, j] : f.pairs) {
    const std::size_t a = index_of_id[i], c = index_of_id[j];
    if (a < s_.sys.n && c < s_.sys.n) g.pairs.push_back({std::min(a, c), std::max(a, c)});
  }
  std::sort(g.pairs.begin(), g.pairs.end());
  f = g;
}

bool Hybrid::advance(EncounterFlags& f, double t, std::vector<Event>& ev) {
  const double h = opts_.dt, G = opts_.G;
  if (f.any()) ++ias_steps_;
  if (!f.peri.empty()) return full_ias15(t, ev);
  // SABA2 (Laskar & Robutel 2001, CMDA 80, 39): D(c1 h) P(h/2) D(c2 h) P(h/2) D(c1 h) with
  // c1 = 1/2 - sqrt(3)/6, c2 = sqrt(3)/3, D the drift and P(tau) = J(tau/2) K(tau) J(tau/2) the
  // perturbation (kick and jump are both O(m/m0) and commute to O((m/m0)^2)).
  constexpr double c1 = 0.5 - 0.28867513459481288225457439025097872782380087563506;
  constexpr double c2 = 0.57735026918962576450914878050195745564760175127013;
  const double stage[3] = {c1 * h, c2 * h, c1 * h};
  bool changed = false;
  double tau = t;
  for (int k = 0; k < 3; ++k) {
    skip_.assign(s_.sys.n, 0);
    for (const auto& [i, j] : f.pairs) skip_[i] = skip_[j] = 1;
    kepler_drift_free(s_, stage[k], G, skip_);
    if (!f.pairs.empty()) {
      const auto merges = drift_encounters(s_, f.pairs, stage[k], tau, opts_, &ias_dt_);
      if (!merges.empty()) {
        apply_merges(merges, f, ev);
        changed = true;
      }
    }
    tau += stage[k];
    if (k == 2) break;
    jump(s_, 0.25 * h);
    kick_far(s_, 0.5 * h, G, f.pairs, external_, ext_bodies_, ext_acc_);
    jump(s_, 0.25 * h);
  }
  return changed;
}

void Hybrid::step() {
  const double h = opts_.dt, t = time();
  const double fh = opts_.encounter_hill_radii;
  q_start_ = s_.Q;
  v_start_ = s_.V;
  const double hint = ias_dt_;
  EncounterFlags f = find_encounters(s_, opts_.G, fh, h, +1.0);
  std::vector<Event> ev;
  for (;;) {
    ev.clear();
    if (advance(f, t, ev)) break;  // a collision: the step cannot be taken back
    const EncounterFlags end = find_encounters(s_, opts_.G, fh, h, -1.0);
    if (f.contains(end)) break;
    // A flag raised only at the end: redo the step with it (TRACE's reversibility check).
    f.merge(end);
    s_.Q = q_start_;
    s_.V = v_start_;
    ias_dt_ = hint;
    ++redone_;
  }
  ++steps_;
  for (auto& e : ev) events_.push_back(std::move(e));
  remove_ejected(time());
  report(f, time());
  last_ = f;
}

void Hybrid::remove_ejected(double t) {
  if (!(opts_.ejection_distance > 0.0)) return;
  s_.inertial(xs_, vs_);
  bool far = false;
  for (std::size_t i = 1; i < s_.sys.n; ++i) far |= xs_[i].norm() > opts_.ejection_distance;
  if (!far) return;
  PointMasses b = s_.to_bodies(opts_.G);
  auto ev = eject_unbound(b, t, opts_.G, opts_.ejection_distance);
  if (ev.empty()) return;
  for (auto& e : ev) events_.push_back(std::move(e));
  s_.from_bodies(b);
}

void Hybrid::report(const EncounterFlags& f, double t) {
  if (f.any() == in_encounter_) return;
  in_encounter_ = f.any();
  if (!in_encounter_) {
    events_.push_back({Event::Kind::encounter_end, t, "encounter over: all bodies on WH"});
    return;
  }
  const auto name = [&](std::size_t k) { return s_.sys.meta.name[s_.sys.ext[k]]; };
  std::string d = "close encounter (IAS15):";
  for (const auto& [i, j] : f.pairs) d.append(" ").append(name(i)).append("-").append(name(j));
  for (std::size_t i : f.peri) d.append(" ").append(name(i)).append(" near ").append(name(0));
  events_.push_back({Event::Kind::encounter_start, t, d});
}

PointMasses Hybrid::synchronised() const {
  return s_.to_bodies(opts_.G);
}

std::vector<Event> Hybrid::take_events() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

}  // namespace orbita::nbody::detail
