#pragma once
// Hybrid integrator (a TRACE-like switch, Lu et al. 2024; cf. MERCURY's changeover, Chambers 1999):
// Wisdom-Holman steps while the planets are well separated; when any pair comes within
// encounter_hill_radii Hill radii (plus the distance it closes in one step) the whole system is
// handed to IAS15 for whole steps of the same dt grid, and back to WH once the encounter is over.
// WH is symplectic only between switches, but the energy error of an encounter is IAS15's
// (~1e-15) instead of WH's (which grows as the interaction stops being a small perturbation).
// Collisions (bodies with radius) merge conserving mass and momentum; ejections are removed.
#include <memory>
#include <vector>

#include "../ias15/ias15.hpp"
#include "../wh/wisdom_holman.hpp"
#include "orbita/nbody/integrator.hpp"

namespace orbita::nbody::detail {

class Hybrid final : public Integrator {
 public:
  explicit Hybrid(const Options& o);
  std::string name() const override { return "hybrid (wh + ias15)"; }
  void init(const PointMasses& bodies, double t0) override;
  void step() override;
  double time() const override { return t0_ + static_cast<double>(steps_) * opts_.dt; }
  PointMasses synchronized() const override;
  std::vector<Event> take_events() override;
  void set_external_force(ExternalForce f) override;
  std::map<std::string, std::vector<double>> save() const override;
  void restore(const std::map<std::string, std::vector<double>>& state,
               const PointMasses& bodies) override;
  bool in_encounter() const { return encounter_; }

 private:
  void start(const PointMasses& bodies, double t, bool encounter);
  bool encounter_now(const PointMasses& b) const;
  void ias_steps_to(double t_next);

  Options opts_;
  double t0_ = 0.0;
  long long steps_ = 0;
  bool encounter_ = false;
  WisdomHolman wh_;
  Ias15 ias_;
  std::vector<Event> events_;
  mutable std::vector<Vec3> xs_, vs_;
};

}  // namespace orbita::nbody::detail
