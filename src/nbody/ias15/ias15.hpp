#pragma once
// IAS15: 15th-order implicit Gauss-Radau integrator with adaptive steps (Everhart 1985; Rein &
// Spiegel 2015, MNRAS 446, 1424). Errors stay below double round-off for smooth problems, so it is
// the accurate reference for the symplectic schemes and handles close encounters.
//   Step: predictor-corrector iteration of the b coefficients at the 7 Gauss-Radau substeps until
//   the last one changes by < 1e-16 relative; step-size control from the time scales of a and its
//   derivatives (Pham, Rein & Spiegel 2024), reject if dt_new < dt/4; compensated summation of x,
//   v.
#include <array>
#include <vector>

#include "common/finite.hpp"
#include "common/flat_system.hpp"
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody::detail {

class Ias15 final : public Integrator {
 public:
  explicit Ias15(const Options& o);
  std::string name() const override { return "ias15"; }
  void init(const PointMasses& bodies, double t0) override;
  void step() override;
  void integrate_to(double t) override;
  void step_toward(double t_max) override;
  double time() const override { return t_; }
  PointMasses synchronised() const override;
  bool state_finite() const override {
    return all_finite(sys_.m) && all_finite(x0_) && all_finite(v0_);
  }
  std::map<std::string, std::vector<double>> save() const override;
  void restore(const std::map<std::string, std::vector<double>>& state,
               const PointMasses& bodies) override;
  double next_dt() const { return dt_; }
  // Direct access for the hybrid integrator (internal order, inertial).
  const FlatSystem& system() const { return sys_; }

 private:
  using Coeffs = std::array<std::vector<Vec3>, 7>;
  void accelerations(const std::vector<Vec3>& x, const std::vector<Vec3>& v, std::vector<Vec3>& a);
  bool try_step(double dt);  // false: rejected, dt_ shortened
  void g_from_b();
  void substep_state(int s, double dt);  // x_, v_ at substep s
  void iterate(double dt);               // predictor-corrector to convergence of b
  double proposed_step(double dt) const;
  void accept(double dt, double dt_new);
  void predict(double ratio);  // b, e from the last successful step's br, er
  void allocate();

  Options opts_;
  FlatSystem sys_;
  double t_ = 0.0, ct_ = 0.0;  // time and its compensation
  double dt_ = 0.0, dt_done_ = 0.0;
  std::vector<Vec3> x0_, v0_, a0_, csx_, csv_;
  Coeffs b_, e_, br_, er_, g_;
  // Work arrays.
  std::vector<Vec3> x_, v_, a_;
  PointMasses ext_bodies_;
  std::vector<Vec3> ext_acc_;
};

}  // namespace orbita::nbody::detail
