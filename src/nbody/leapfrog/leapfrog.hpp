#pragma once
// Kick-drift-kick leapfrog on the full N-body Hamiltonian H = T(p) + U(q) (Hamilton's equations
// split into the exactly solvable flows of T and U): second order, symplectic, time reversible.
// The reference for the Wisdom-Holman schemes: same splitting idea, but the drift is a straight
// line instead of a Kepler orbit.
#include <vector>

#include "common/finite.hpp"
#include "common/flat_system.hpp"
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody::detail {

class Leapfrog final : public Integrator {
 public:
  explicit Leapfrog(const Options& o);
  std::string name() const override { return "leapfrog"; }
  void init(const PointMasses& bodies, double t0) override;
  void step() override;
  double time() const override { return t0_ + static_cast<double>(steps_) * dt_; }
  PointMasses synchronised() const override;
  bool state_finite() const override {
    return all_finite(sys_.m) && all_finite(x_) && all_finite(v_);
  }
  std::map<std::string, std::vector<double>> save() const override;
  void restore(const std::map<std::string, std::vector<double>>& state,
               const PointMasses& bodies) override;

 private:
  void accelerations();
  Options opts_;
  double dt_, t0_ = 0.0;
  long long steps_ = 0;
  FlatSystem sys_;
  std::vector<Vec3> x_, v_, a_;  // a_ = acceleration at x_ (reused by the next first kick)
  PointMasses ext_bodies_;
  std::vector<Vec3> ext_acc_;
};

}  // namespace orbita::nbody::detail
