// IAS15 step, step-size control and prediction (Rein & Spiegel 2015, sec. 2-3).
#include "ias15.hpp"

#include <algorithm>
#include <cmath>

#include "gauss_radau.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/nbody/gravity.hpp"

namespace orbita::nbody::detail {

namespace {

constexpr double kSafety = 0.25;           // reject steps that should shrink by more than this
constexpr int kMaxIterations = 12;         // predictor-corrector iterations per step
constexpr double kConverged = 1e-16;       // relative change of b6 that ends the iteration
constexpr double kMaxPredictRatio = 20.0;  // beyond this growth the old b are no guide

// Kahan-compensated x += dx.
inline void add_compensated(Vec3& x, Vec3& c, const Vec3& dx) {
  const Vec3 y = dx - c;
  const Vec3 t = x + y;
  c = (t - x) - y;
  x = t;
}

}  // namespace

Ias15::Ias15(const Options& o) : opts_(o), dt_(o.dt) {}

void Ias15::allocate() {
  const std::size_t n = sys_.n;
  for (auto* v : {&x0_, &v0_, &a0_, &csx_, &csv_, &x_, &v_, &a_}) v->assign(n, Vec3::Zero());
  for (Coeffs* c : {&b_, &e_, &br_, &er_, &g_})
    for (auto& k : *c) k.assign(n, Vec3::Zero());
}

void Ias15::accelerations(const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                          std::vector<Vec3>& a) {
  direct_accelerations(opts_.G, sys_.nm, sys_.n, sys_.m.data(), x.data(), a.data());
  sys_.add_external(external_, x.data(), v.data(), a.data(), ext_bodies_, ext_acc_);
}

void Ias15::init(const PointMasses& bodies, double t0) {
  sys_.build(bodies);
  allocate();
  sys_.gather(bodies, x0_.data(), v0_.data());
  t_ = t0;
  ct_ = 0.0;
  dt_done_ = 0.0;
  dt_ = opts_.dt;  // a fresh start does not depend on earlier runs
  accelerations(x0_, v0_, a0_);
  if (!(dt_ > 0.0)) {
    // No dt given: a hundredth of the shortest dynamical time r^(3/2) / sqrt(G m0) about body 0.
    dt_ = 1.0;
    for (std::size_t i = 1; i < sys_.n; ++i) {
      const double r = (x0_[i] - x0_[0]).norm();
      dt_ = std::min(dt_, 0.01 * r * std::sqrt(r / (opts_.G * sys_.m[0])));
    }
  }
}

void Ias15::predict(double ratio) {
  const std::size_t n = sys_.n;
  if (dt_done_ == 0.0 || ratio > kMaxPredictRatio) {
    for (int k = 0; k < 7; ++k) {
      std::fill(b_[k].begin(), b_[k].end(), Vec3::Zero());
      std::fill(e_[k].begin(), e_[k].end(), Vec3::Zero());
    }
    return;
  }
  // a_old(1 + q h) re-expanded in powers of h: the coefficient of h^(k+1) is
  //   e_k = q^(k+1) sum_{j >= k} binom(j+1, k+1) b_j;
  // the correction found last step (b - e) is carried over (Everhart 1985).
  double qp[8];
  qp[0] = 1.0;
  for (int k = 1; k < 8; ++k) qp[k] = qp[k - 1] * ratio;
  static constexpr double binom[8][8] = {{1},
                                         {1, 1},
                                         {1, 2, 1},
                                         {1, 3, 3, 1},
                                         {1, 4, 6, 4, 1},
                                         {1, 5, 10, 10, 5, 1},
                                         {1, 6, 15, 20, 15, 6, 1},
                                         {1, 7, 21, 35, 35, 21, 7, 1}};
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 7; ++k) {
      Vec3 s = Vec3::Zero();
      for (int j = k; j < 7; ++j) s += binom[j + 1][k + 1] * br_[j][i];
      e_[k][i] = qp[k + 1] * s;
      b_[k][i] = e_[k][i] + (br_[k][i] - er_[k][i]);
    }
  }
}

// g from the predicted b: invert b_j = sum_{k>=j} c[k][j] g_k (upper triangular, back
// substitution).
void Ias15::g_from_b() {
  const GaussRadau& gr = gauss_radau();
  for (std::size_t i = 0; i < sys_.n; ++i)
    for (int k = 6; k >= 0; --k) {
      Vec3 s = b_[k][i];
      for (int j = k + 1; j < 7; ++j) s -= gr.c[j][k] * g_[j][i];
      g_[k][i] = s / gr.c[k][k];
    }
}

// Position and velocity at substep s from the power series (integrated twice / once).
void Ias15::substep_state(int s, double dt) {
  const double hs = GaussRadau::h[s];
  const auto& B = b_;
  for (std::size_t i = 0; i < sys_.n; ++i) {
    const Vec3 xs = ((((((B[6][i] * (7.0 * hs / 9.0) + B[5][i]) * (6.0 * hs / 8.0) + B[4][i]) *
                            (5.0 * hs / 7.0) +
                        B[3][i]) *
                           (4.0 * hs / 6.0) +
                       B[2][i]) *
                          (3.0 * hs / 5.0) +
                      B[1][i]) *
                         (2.0 * hs / 4.0) +
                     B[0][i]) *
                        (hs / 3.0) +
                    a0_[i];
    x_[i] = x0_[i] + dt * hs * v0_[i] + (dt * dt * hs * hs / 2.0) * xs;
    const Vec3 vs = ((((((B[6][i] * (7.0 * hs / 8.0) + B[5][i]) * (6.0 * hs / 7.0) + B[4][i]) *
                            (5.0 * hs / 6.0) +
                        B[3][i]) *
                           (4.0 * hs / 5.0) +
                       B[2][i]) *
                          (3.0 * hs / 4.0) +
                      B[1][i]) *
                         (2.0 * hs / 3.0) +
                     B[0][i]) *
                        (hs / 2.0) +
                    a0_[i];
    v_[i] = v0_[i] + dt * hs * vs;
  }
}

// Predictor-corrector iterations: at each substep the new acceleration gives g_s by Newton divided
// differences, and the change of g_s goes into b (b_j += c[s-1][j] dg). Ends when b6 has converged
// relative to the accelerations, or has reached its round-off floor.
void Ias15::iterate(double dt) {
  const GaussRadau& gr = gauss_radau();
  const auto& h = GaussRadau::h;
  double prev_error = 1e300;
  for (int it = 0; it < kMaxIterations; ++it) {
    double max_db6 = 0.0, max_a = 0.0;
    for (int s = 1; s <= 7; ++s) {
      const double hs = h[s];
      substep_state(s, dt);
      accelerations(x_, v_, a_);
      for (std::size_t i = 0; i < sys_.n; ++i) {
        Vec3 gs = (a_[i] - a0_[i]) / hs;
        for (int j = 1; j < s; ++j) gs = (gs - g_[j - 1][i]) / (hs - h[j]);
        const Vec3 dg = gs - g_[s - 1][i];
        g_[s - 1][i] = gs;
        for (int j = 0; j < s; ++j) b_[j][i] += gr.c[s - 1][j] * dg;
        if (s == 7) {
          max_db6 = std::max(max_db6, (gr.c[6][6] * dg).cwiseAbs().maxCoeff());
          max_a = std::max(max_a, a_[i].cwiseAbs().maxCoeff());
        }
      }
    }
    const double error = max_a > 0.0 ? max_db6 / max_a : 0.0;
    if (error < kConverged) break;
    if (it > 2 && error >= prev_error) break;  // round-off floor reached
    prev_error = error;
  }
}

// Step-size control (Pham, Rein & Spiegel 2024, MNRAS 527, 11664): from the acceleration and its
// first two time derivatives at the end of the step, y2 = |a|^2, y3 = |da/dt|^2, y4 =
// |d2a/dt2|^2, each body has the time scale tau = sqrt(2 y2 / (y3 + sqrt(y2 y4))) and
//   dt_new = (7! eps)^(1/7) min tau.
// Unlike the original max|b6| / max|a| ratio this uses low derivatives, which are not swamped by
// round-off when a close pair sits far from the origin (b6 then stops shrinking with dt).
double Ias15::proposed_step(double dt) const {
  double min_tau2 = 1e300;
  for (std::size_t i = 0; i < sys_.n; ++i) {
    Vec3 a1 = a0_[i], da = Vec3::Zero(), dda = Vec3::Zero();
    for (int k = 0; k < 7; ++k) {
      a1 += b_[k][i];
      da += (k + 1.0) * b_[k][i];
      if (k > 0) dda += (k + 1.0) * k * b_[k][i];
    }
    da /= dt;
    dda /= dt * dt;
    const double y2 = a1.squaredNorm(), y3 = da.squaredNorm(), y4 = dda.squaredNorm();
    const double den = y3 + std::sqrt(y2 * y4);
    if (y2 > 0.0 && den > 0.0) min_tau2 = std::min(min_tau2, 2.0 * y2 / den);
  }
  double dt_new = dt / kSafety;
  if (min_tau2 < 1e300)
    dt_new = std::copysign(std::pow(5040.0 * opts_.epsilon, 1.0 / 7.0) * std::sqrt(min_tau2), dt);
  if (!std::isfinite(dt_new)) throw RunError("IAS15: non-finite step size (state became NaN?)");
  return dt_new;
}

// Accept: x1 = x0 + dt v0 + dt^2 (a0/2 + b0/6 + b1/12 + ... + b6/72), v1 = v0 + dt (a0 + b0/2 +
// ... + b6/8), with compensated sums for x, v and t; the next step's b are predicted from these.
void Ias15::accept(double dt, double dt_new) {
  for (std::size_t i = 0; i < sys_.n; ++i) {
    Vec3 dx = a0_[i] / 2.0, dv = a0_[i];
    for (int k = 0; k < 7; ++k) {
      dx += b_[k][i] / ((k + 2.0) * (k + 3.0));
      dv += b_[k][i] / (k + 2.0);
    }
    add_compensated(x0_[i], csx_[i], dt * v0_[i] + dt * dt * dx);
    add_compensated(v0_[i], csv_[i], dt * dv);
  }
  {
    const double y = dt - ct_;
    const double t = t_ + y;
    ct_ = (t - t_) - y;
    t_ = t;
  }
  for (int k = 0; k < 7; ++k) {
    br_[k] = b_[k];
    er_[k] = e_[k];
  }
  dt_done_ = dt;
  dt_ = dt_new;
  predict(dt_ / dt_done_);
  accelerations(x0_, v0_, a0_);
}

bool Ias15::try_step(double dt) {
  // A trial step may be absurdly short right after a rejection (the substeps of a too-long step
  // can pass through a near-singular configuration); only a step below round-off of t is fatal.
  if (std::fabs(dt) < 1e-15 * std::max(1.0, std::fabs(t_)))
    throw RunError("IAS15: step size underflow at t = " + std::to_string(t_) +
                   " (bodies closer than round-off allows; give them radii to collide)");
  g_from_b();
  iterate(dt);
  double dt_new = proposed_step(dt);
  if (std::fabs(dt_new) < kSafety * std::fabs(dt)) {
    dt_ = dt_new;  // reject: redo with the smaller step
    predict(dt_done_ != 0.0 ? dt_ / dt_done_ : 0.0);
    return false;
  }
  if (std::fabs(dt_new) > std::fabs(dt) / kSafety) dt_new = dt / kSafety;
  accept(dt, dt_new);
  return true;
}

void Ias15::step() {
  for (int attempt = 0; attempt < 64; ++attempt)
    if (try_step(dt_)) return;
  throw RunError("IAS15: step rejected 64 times in a row at t = " + std::to_string(t_));
}

void Ias15::step_toward(double t) {
  const double remaining = t - t_;
  if (!(remaining > 0.0) || dt_ < remaining) {
    step();
    return;
  }
  // Shorten the step to land on t (re-predicting b for the new length), then restore dt.
  const double dt_keep = dt_;
  dt_ = remaining;
  predict(dt_done_ != 0.0 ? dt_ / dt_done_ : 0.0);
  step();
  if (std::fabs(t - t_) <= 4e-16 * std::fabs(t)) {
    t_ = t;
    ct_ = 0.0;
    if (dt_ < dt_keep) {
      dt_ = dt_keep;
      predict(dt_ / dt_done_);
    }
  }
}

void Ias15::integrate_to(double t) {
  while (t_ < t) step_toward(t);
}

PointMasses Ias15::synchronised() const {
  return sys_.scatter(x0_.data(), v0_.data(), a0_.data());
}

}  // namespace orbita::nbody::detail
