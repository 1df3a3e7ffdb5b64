// Kick-drift-kick leapfrog:  v += (h/2) a(x);  x += h v;  v += (h/2) a(x).
#include "leapfrog.hpp"

#include "orbita/core/errors.hpp"
#include "orbita/nbody/gravity.hpp"

namespace orbita::nbody::detail {

Leapfrog::Leapfrog(const Options& o) : opts_(o), dt_(o.dt) {
  if (!(dt_ > 0.0)) throw ConfigError("[nbody]", "dt", "the leapfrog integrator needs dt > 0");
}

void Leapfrog::accelerations() {
  direct_accelerations(opts_.G, sys_.nm, sys_.n, sys_.m.data(), x_.data(), a_.data());
  sys_.add_external(external_, x_.data(), v_.data(), a_.data(), ext_bodies_, ext_acc_);
}

void Leapfrog::init(const PointMasses& bodies, double t0) {
  sys_.build(bodies);
  t0_ = t0;
  steps_ = 0;
  x_.assign(sys_.n, Vec3::Zero());
  v_.assign(sys_.n, Vec3::Zero());
  a_.assign(sys_.n, Vec3::Zero());
  sys_.gather(bodies, x_.data(), v_.data());
  accelerations();
}

void Leapfrog::step() {
  const double h = dt_;
  for (std::size_t i = 0; i < sys_.n; ++i) {
    v_[i] += 0.5 * h * a_[i];
    x_[i] += h * v_[i];
  }
  accelerations();
  for (std::size_t i = 0; i < sys_.n; ++i) v_[i] += 0.5 * h * a_[i];
  ++steps_;
}

PointMasses Leapfrog::synchronised() const {
  return sys_.scatter(x_.data(), v_.data(), a_.data());
}

std::map<std::string, std::vector<double>> Leapfrog::save() const {
  std::map<std::string, std::vector<double>> s;
  sys_.save(s);
  s["clock"] = {t0_, static_cast<double>(steps_), dt_};
  s["x"] = flatten(x_);
  s["v"] = flatten(v_);
  s["a"] = flatten(a_);
  return s;
}

void Leapfrog::restore(const std::map<std::string, std::vector<double>>& s,
                       const PointMasses& bodies) {
  sys_.restore(s, bodies);
  const auto& clock = field(s, "clock", 3);
  t0_ = clock[0];
  steps_ = static_cast<long long>(clock[1]);
  if (clock[2] != dt_) throw InputError("checkpoint: dt differs from the scene's [nbody] dt");
  unflatten(field(s, "x", 3 * sys_.n), x_);
  unflatten(field(s, "v", 3 * sys_.n), v_);
  unflatten(field(s, "a", 3 * sys_.n), a_);
}

}  // namespace orbita::nbody::detail
