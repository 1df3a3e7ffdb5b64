#include "hybrid.hpp"

#include "encounters.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::nbody::detail {

namespace {
Options ias_options(Options o) {
  o.integrator = IntegratorKind::ias15;
  o.dt = o.dt / 10.0;  // first trial step; IAS15 adapts it
  return o;
}
}  // namespace

Hybrid::Hybrid(const Options& o) : opts_(o), wh_(o), ias_(ias_options(o)) {
  if (!(o.dt > 0.0)) throw ConfigError("[nbody]", "dt", "the hybrid integrator needs dt > 0");
}

void Hybrid::set_external_force(ExternalForce f) {
  external_ = f;
  wh_.set_external_force(f);
  ias_.set_external_force(std::move(f));
}

bool Hybrid::encounter_now(const PointMasses& b) const {
  FlatSystem s;
  s.build(b);
  xs_.resize(s.n);
  vs_.resize(s.n);
  s.gather(b, xs_.data(), vs_.data());
  return any_close_encounter(s.m.data(), s.nm, s.n, xs_.data(), vs_.data(),
                             opts_.encounter_hill_radii, opts_.dt);
}

// (Re)starts the integrator of the current mode from a synchronised barycentric state.
void Hybrid::start(const PointMasses& bodies, double t, bool encounter) {
  if (encounter != encounter_)
    events_.push_back(
        {encounter ? Event::Kind::encounter_start : Event::Kind::encounter_end, t,
         encounter ? "close encounter: switching to IAS15" : "encounter over: back to WH"});
  encounter_ = encounter;
  if (encounter) {
    ias_.init(bodies, t);
  } else {
    // WH keeps its own clock: t0 = t, steps counted from there.
    wh_.init(bodies, t);
  }
}

void Hybrid::init(const PointMasses& bodies, double t0) {
  t0_ = t0;
  steps_ = 0;
  encounter_ = false;
  events_.clear();
  PointMasses b = bodies;
  for (auto& e : collide_and_eject(b, t0, opts_.G, opts_.ejection_distance)) events_.push_back(e);
  start(b, t0, encounter_now(b));
}

void Hybrid::ias_steps_to(double t_next) {
  // IAS15 steps (the last one shortened onto the grid), with a collision check after each.
  while (ias_.time() < t_next) {
    if (ias_.time() + ias_.next_dt() >= t_next)
      ias_.integrate_to(t_next);
    else
      ias_.step();
    PointMasses b = ias_.synchronized();
    const std::size_t before = b.size();
    auto ev = collide_and_eject(b, ias_.time(), opts_.G, opts_.ejection_distance);
    if (b.size() != before) ias_.init(b, ias_.time());
    for (auto& e : ev) events_.push_back(e);
  }
}

void Hybrid::step() {
  const double t_next = t0_ + static_cast<double>(steps_ + 1) * opts_.dt;
  if (!encounter_) {
    // Cheap look at the unsynchronised WH state first; synchronise only when it looks close.
    const FlatSystem& s = wh_.system();
    wh_.current_inertial(xs_, vs_);
    const bool close = any_close_encounter(s.m.data(), s.nm, s.n, xs_.data(), vs_.data(),
                                           opts_.encounter_hill_radii, opts_.dt);
    if (close) {
      PointMasses b = wh_.synchronized();
      if (encounter_now(b)) start(b, time(), true);
    }
  }
  if (encounter_) {
    ias_steps_to(t_next);
    ++steps_;
    PointMasses b = ias_.synchronized();
    if (!encounter_now(b)) start(b, time(), false);
    return;
  }
  wh_.step();
  ++steps_;
  if (opts_.ejection_distance > 0.0) {
    // Ejections during quiet WH phases (a body drifting away unbound).
    const FlatSystem& s = wh_.system();
    wh_.current_inertial(xs_, vs_);
    bool far = false;
    for (std::size_t i = 1; i < s.n; ++i) far |= xs_[i].norm() > opts_.ejection_distance;
    if (far) {
      PointMasses b = wh_.synchronized();
      const std::size_t before = b.size();
      auto ev = collide_and_eject(b, time(), opts_.G, opts_.ejection_distance);
      for (auto& e : ev) events_.push_back(e);
      if (b.size() != before) start(b, time(), false);
    }
  }
}

PointMasses Hybrid::synchronized() const {
  return encounter_ ? ias_.synchronized() : wh_.synchronized();
}

std::vector<Event> Hybrid::take_events() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

std::map<std::string, std::vector<double>> Hybrid::save() const {
  auto inner = encounter_ ? ias_.save() : wh_.save();
  std::map<std::string, std::vector<double>> s;
  for (auto& [k, v] : inner) s["inner." + k] = v;
  s["hybrid"] = {t0_, static_cast<double>(steps_), encounter_ ? 1.0 : 0.0};
  return s;
}

void Hybrid::restore(const std::map<std::string, std::vector<double>>& s,
                     const PointMasses& bodies) {
  const auto& h = field(s, "hybrid", 3);
  t0_ = h[0];
  steps_ = static_cast<long long>(h[1]);
  encounter_ = h[2] != 0.0;
  std::map<std::string, std::vector<double>> inner;
  for (auto& [k, v] : s)
    if (k.rfind("inner.", 0) == 0) inner[k.substr(6)] = v;
  if (encounter_)
    ias_.restore(inner, bodies);
  else
    wh_.restore(inner, bodies);
}

}  // namespace orbita::nbody::detail
