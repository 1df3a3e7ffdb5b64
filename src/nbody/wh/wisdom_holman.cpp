// Wisdom-Holman integrator: state handling, stepping, synchronisation and checkpoints.
#include "wisdom_holman.hpp"

#include "orbita/core/errors.hpp"
#include "orbita/nbody/coordinates.hpp"
#include "orbita/nbody/gravity.hpp"

namespace orbita::nbody::detail {

WisdomHolman::WisdomHolman(const Options& o)
    : opts_(o),
      dt_(o.dt),
      dkd_(o.coordinates == Coordinates::jacobi && o.splitting == Splitting::dkd) {
  if (!(dt_ > 0.0)) throw ConfigError("[nbody]", "dt", "the Wisdom-Holman integrator needs dt > 0");
}

std::string WisdomHolman::name() const {
  if (opts_.coordinates != Coordinates::jacobi) return "wh (democratic heliocentric)";
  return dkd_ ? "wh (jacobi, dkd)" : "wh (jacobi, kdk)";
}

void WisdomHolman::setup_masses() {
  const std::size_t n = sys_.n;
  mu_.assign(n, 0.0);
  // Jacobi: H_Kepler,i = p'^2/(2 m'_i) - G m_i eta_{i-1} / r'_i with m'_i = m_i eta_{i-1}/eta_i,
  // i.e. mu_i = G eta_i (test particles: G times the total massive mass).
  // Democratic heliocentric: mu_i = G m_0.
  double eta = sys_.m[0];
  for (std::size_t i = 1; i < n; ++i) {
    eta += sys_.m[i];
    mu_[i] = opts_.G * (opts_.coordinates == Coordinates::jacobi ? eta : sys_.m[0]);
  }
  for (auto* w : {&xi_, &vi_, &ai_, &aj_, &sx_, &sv_, &acc_, &oxi_, &ovi_, &oai_, &xt_})
    w->assign(n, Vec3::Zero());
  acc_current_ = false;
}

void WisdomHolman::to_canonical(const Vec3* xi, const Vec3* vi, Vec3* x, Vec3* v) const {
  const double* m = sys_.m.data();
  if (opts_.coordinates == Coordinates::jacobi) {
    inertial_to_jacobi(sys_.n, m, xi, x);
    inertial_to_jacobi(sys_.n, m, vi, v);
  } else {
    inertial_to_democratic(sys_.n, m, xi, vi, x, v);
  }
}

void WisdomHolman::to_inertial(const Vec3* x, const Vec3* v, Vec3* xi, Vec3* vi) const {
  const double* m = sys_.m.data();
  if (opts_.coordinates == Coordinates::jacobi) {
    jacobi_to_inertial(sys_.n, m, x, xi);
    jacobi_to_inertial(sys_.n, m, v, vi);
  } else {
    democratic_to_inertial(sys_.n, m, x, v, xi, vi);
  }
}

void WisdomHolman::init(const PointMasses& bodies, double t0) {
  sys_.build(bodies);
  setup_masses();
  t0_ = t0;
  steps_ = 0;
  x_.assign(sys_.n, Vec3::Zero());
  v_.assign(sys_.n, Vec3::Zero());
  sys_.gather(bodies, xi_.data(), vi_.data());
  to_canonical(xi_.data(), vi_.data(), x_.data(), v_.data());
  synced_ = true;
  if (opts_.corrector != 0 && dkd_) apply_corrector(+1.0, x_.data(), v_.data());
  if (opts_.corrector != 0 && !dkd_) {
    // Real -> mapping coordinates. The correctors are derived for the drift-kick-drift map D(h/2)
    // K(h) D(h/2); the kick-drift-kick map is its conjugate by T = K(h/2) D(h/2):
    //   (KDK)^n = T (DKD)^n T^-1, so real -> C -> D(-h/2) -> K(-h/2) -> (KDK)^n -> K(h/2) D(h/2)
    //   C^-1.
    apply_corrector(+1.0, x_.data(), v_.data());
    drift(-0.5 * dt_, x_.data(), v_.data());
    kernel_interaction(x_.data(), v_.data());
    apply_kick(-0.5 * dt_, v_.data());
  }
}

void WisdomHolman::step() {
  const double h = dt_;
  Vec3* x = x_.data();
  Vec3* v = v_.data();
  if (dkd_) {
    const double hd = synced_ ? 0.5 * h : h;  // pending half drift merged with this step's first
    if (fused_test_particle_step()) {
      dkd_test_particle_step(hd, h, x, v);
    } else {
      drift(hd, x, v);
      kernel_interaction(x, v);
      apply_kick(h, v);
    }
    synced_ = false;
    ++steps_;
    return;
  }
  // Pending half kick merged with this step's first one; the accelerations may already be known.
  if (!(acc_current_ && !external_)) kernel_interaction(x, v);
  apply_kick(synced_ ? 0.5 * h : h, v);
  acc_current_ = false;
  if (opts_.coordinates == Coordinates::jacobi) {
    drift(h, x, v);
  } else {
    jump(0.5 * h, x, v);
    drift(h, x, v);
    jump(0.5 * h, x, v);
  }
  synced_ = false;
  ++steps_;
}

void WisdomHolman::synchronize_work() const {
  sx_ = x_;
  sv_ = v_;
  const std::size_t n = sys_.n;
  bool have_acc = false;
  if (dkd_) {
    const double pending = synced_ ? 0.0 : 0.5 * dt_;
    if (opts_.corrector != 0)
      apply_corrector(-1.0, sx_.data(), sv_.data(), pending);
    else if (pending != 0.0)
      drift(pending, sx_.data(), sv_.data());
  } else if (opts_.corrector == 0) {
    if (!synced_) {
      // The pending K(h/2), at the positions of x_: its accelerations serve the next step too, and
      // without an external force ai_ is the output's gravitational acceleration.
      if (!(acc_current_ && !external_)) kernel_interaction(x_.data(), v_.data());
      acc_current_ = true;
      apply_kick(0.5 * dt_, sv_.data());
      if (!external_ && opts_.coordinates == Coordinates::jacobi &&
          opts_.kernel == Kernel::standard) {
        oai_ = ai_;
        have_acc = true;
      }
    }
  } else {
    // T's K(h/2) on top of the pending one, then D(h/2) merged into the inverse corrector.
    kernel_interaction(sx_.data(), sv_.data());
    apply_kick(synced_ ? 0.5 * dt_ : dt_, sv_.data());
    apply_corrector(-1.0, sx_.data(), sv_.data(), 0.5 * dt_);
  }
  to_inertial(sx_.data(), sv_.data(), oxi_.data(), ovi_.data());
  if (!have_acc) direct_accelerations(opts_.G, sys_.nm, n, sys_.m.data(), oxi_.data(), oai_.data());
}

void WisdomHolman::current_inertial(std::vector<Vec3>& x, std::vector<Vec3>& v) const {
  x.resize(sys_.n);
  v.resize(sys_.n);
  to_inertial(x_.data(), v_.data(), x.data(), v.data());
}

void WisdomHolman::synchronised_into(PointMasses& out) const {
  synchronize_work();
  sys_.scatter_into(out, oxi_.data(), ovi_.data(), oai_.data());
}

PointMasses WisdomHolman::synchronised() const {
  PointMasses out;
  synchronised_into(out);
  return out;
}

std::map<std::string, std::vector<double>> WisdomHolman::save() const {
  std::map<std::string, std::vector<double>> s;
  sys_.save(s);
  s["clock"] = {t0_, static_cast<double>(steps_), dt_, synced_ ? 1.0 : 0.0};
  s["x"] = flatten(x_);
  s["v"] = flatten(v_);
  return s;
}

void WisdomHolman::restore(const std::map<std::string, std::vector<double>>& s,
                           const PointMasses& bodies) {
  sys_.restore(s, bodies);
  setup_masses();
  const auto& clock = field(s, "clock", 4);
  t0_ = clock[0];
  steps_ = static_cast<long long>(clock[1]);
  if (clock[2] != dt_) throw InputError("checkpoint: dt differs from the scene's [nbody] dt");
  synced_ = clock[3] != 0.0;
  unflatten(field(s, "x", 3 * sys_.n), x_);
  unflatten(field(s, "v", 3 * sys_.n), v_);
  acc_current_ = false;
}

}  // namespace orbita::nbody::detail
