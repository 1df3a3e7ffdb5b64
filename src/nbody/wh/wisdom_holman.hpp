#pragma once
// Wisdom-Holman mapping (Wisdom & Holman 1991, AJ 102, 1528), in Jacobi coordinates either
//   step(h) = Drift(h/2) o Kick(h) o Drift(h/2)     (splitting "dkd", default)  or
//   step(h) = Kick(h/2) o Drift(h) o Kick(h/2)      (splitting "kdk")
// Kick = exp(h L_{H_interaction}) (impulsive velocity change), Drift = exp(h L_{H_Kepler}) (each
// body moves on its Kepler orbit, solved exactly with f and g functions). In democratic
// heliocentric coordinates the star's kinetic energy is a third operator, the Jump (Duncan et al.
// 1998):
//   step(h) = Kick(h/2) o Jump(h/2) o Drift(h) o Jump(h/2) o Kick(h/2).
// Consecutive outer half operators are merged; synchronised() applies the pending half operator
// (and the inverse symplectic corrector) to a copy of the state.
#include <cmath>
#include <vector>

#include "common/finite.hpp"
#include "common/flat_system.hpp"
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody::detail {

class WisdomHolman final : public Integrator {
 public:
  explicit WisdomHolman(const Options& o);
  std::string name() const override;
  void init(const PointMasses& bodies, double t0) override;
  void step() override;
  double time() const override { return t0_ + static_cast<double>(steps_) * dt_; }
  PointMasses synchronised() const override;
  bool state_finite() const override {
    return all_finite(sys_.m) && all_finite(x_) && all_finite(v_);
  }
  void synchronised_into(PointMasses& out) const override;
  std::map<std::string, std::vector<double>> save() const override;
  void restore(const std::map<std::string, std::vector<double>>& state,
               const PointMasses& bodies) override;

  // The named operators, acting on canonical coordinates (x, v) of this integrator's set.
  void kick(double h, const Vec3* x, Vec3* v) const;  // interaction, impulsive
  // The kick in two parts: the interaction accelerations at (x, v) into acc_, then v += h acc_.
  void interaction(const Vec3* x, const Vec3* v) const;
  void apply_kick(double h, Vec3* v) const;
  // interaction() for Jacobi coordinates with many test particles and no external force, in
  // parts: the massive bodies' accelerations into acc_ (their inertial positions stay in xi_,
  // the Jacobi map's A = aj_[0]); the attraction of the massive bodies at an inertial position;
  // test particle k's Jacobi acceleration from it and its Jacobi position.
  void jacobi_test_particles_interaction(const Vec3* x) const;
  void massive_jacobi_interaction(const Vec3* x) const;
  Vec3 attraction_of_massive(const Vec3& xk) const;
  Vec3 test_particle_jacobi_acceleration(const Vec3& a, const Vec3& xk_jacobi, std::size_t k) const;
  // interaction() of the step's kernel (opts.kernel): the modified kick's accelerations.
  void kernel_interaction(const Vec3* x, const Vec3* v) const;
  void drift(double h, Vec3* x, Vec3* v) const;       // Kepler, exact
  void jump(double h, Vec3* x, const Vec3* v) const;  // democratic heliocentric only
  // DKD with many test particles, no external force and the standard kernel: Drift(hd) then
  // Kick(h) in one parallel region (test_particle_step.cpp); fused_test_particle_step() says
  // whether it applies.
  bool fused_test_particle_step() const;
  void dkd_test_particle_step(double hd, double h, Vec3* x, Vec3* v) const;
  // Inertial positions and velocities of the internal (possibly unsynchronised, uncorrected)
  // state, internal order: cheap, for encounter checks. Also the layout.
  void current_inertial(std::vector<Vec3>& x, std::vector<Vec3>& v) const;
  const FlatSystem& system() const { return sys_; }
  // Symplectic corrector of order opts.corrector (Wisdom, Holman & Touma 1996); sign +1 maps real
  // to mapping coordinates, -1 back. `lead`: a Kepler drift to apply before it (merged into its
  // first drift).
  void apply_corrector(double sign, Vec3* x, Vec3* v, double lead = 0.0) const;

 private:
  void setup_masses();
  void to_canonical(const Vec3* xi, const Vec3* vi, Vec3* x, Vec3* v) const;
  void to_inertial(const Vec3* x, const Vec3* v, Vec3* xi, Vec3* vi) const;
  // Real (synchronised, corrected) inertial state and gravitational accelerations from the
  // internal one, into the output work arrays.
  void synchronize_work() const;

  Options opts_;
  double dt_ = 0.0, t0_ = 0.0;
  long long steps_ = 0;
  bool synced_ = true;  // false: the outer half operator (kick or drift) is pending
  bool dkd_ = true;     // Jacobi with splitting "dkd"
  FlatSystem sys_;
  std::vector<double> mu_;   // Kepler gravitational parameter of each canonical body
  std::vector<Vec3> x_, v_;  // canonical state
  // Work arrays (mutable: synchronised() is const but needs scratch; no allocation per step).
  mutable std::vector<Vec3> xi_, vi_, ai_, aj_, sx_, sv_, acc_, oxi_, ovi_, oai_, xt_;
  // KDK: acc_ holds the interaction accelerations of the current x_ (computed by an output's
  // synchronising half kick; the next step's first kick is at the same positions and reuses them).
  mutable bool acc_current_ = false;
  mutable PointMasses ext_bodies_;
  mutable std::vector<Vec3> ext_acc_;
};

// Inline: called once per test particle from the threaded loops.
inline Vec3 WisdomHolman::attraction_of_massive(const Vec3& xk) const {
  const double G = opts_.G;
  const double* m = sys_.m.data();
  const Vec3* xm = xi_.data();
  Vec3 a = Vec3::Zero();
  for (std::size_t j = 0; j < sys_.nm; ++j) {
    const Vec3 d = xm[j] - xk;
    const double r2 = d.squaredNorm();
    a += (G * m[j] / (r2 * std::sqrt(r2))) * d;
  }
  return a;
}

inline Vec3 WisdomHolman::test_particle_jacobi_acceleration(const Vec3& a, const Vec3& xk_jacobi,
                                                            std::size_t k) const {
  const double r2 = xk_jacobi.squaredNorm();
  return (a - aj_[0]) + (mu_[k] / (r2 * std::sqrt(r2))) * xk_jacobi;
}

}  // namespace orbita::nbody::detail
